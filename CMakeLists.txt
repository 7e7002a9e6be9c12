# Telltale: upwind sail aerodynamics and flying shape (Maskew & DeBord 2009 method).
# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
# C is enabled because Debian's VTK config defines VTK::mpi, which needs MPI::MPI_C.
project(Telltale VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Upwind sail performance and flying-shape prediction")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(TELLTALE_BUILD_GUI "Build viz/ and the Qt 6 desktop application" ON)
option(TELLTALE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(TELLTALE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TELLTALE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(TELLTALE_FUZZ "Build the libFuzzer targets of fuzz/ (clang only; ASan + UBSan)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

# The linker: lld where the compiler takes it. GNU ld spends 3-4 s of CPU on each of the ~90
# programs (the GUI tests link Qt, VTK and OCCT), lld about 0.4 s; ccache caches no link, so
# that is about 5 CPU-minutes in every build, warm cache or not. Empty: the compiler's default.
set(TELLTALE_LINKER "lld" CACHE STRING "Linker for -fuse-ld= (lld, gold, bfd; empty: the compiler's default)")
if(TELLTALE_LINKER)
  include(CheckLinkerFlag)
  check_linker_flag(CXX "-fuse-ld=${TELLTALE_LINKER}" TELLTALE_HAVE_LINKER_${TELLTALE_LINKER})
  if(TELLTALE_HAVE_LINKER_${TELLTALE_LINKER})
    add_link_options("-fuse-ld=${TELLTALE_LINKER}")
  else()
    message(STATUS "Linker ${TELLTALE_LINKER} not usable: the compiler's default linker is used")
  endif()
endif()

if(TELLTALE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TELLTALE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TELLTALE_FUZZ needs clang (libFuzzer): scripts/build.sh fuzz")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# The dense LU of the lattice (bodies/blocked_lu.cpp) through a tuned, runtime-dispatched BLAS /
# LAPACK: Debian's OpenBLAS, its OpenMP build (libopenblas-openmp-dev) so that its threads are
# OpenMP's (one pool, the passive wait policy) and follow the solver's thread count. Eigen's
# own GEMM is SSE2 at -O2 without -march (a package cannot assume the machine); OpenBLAS picks
# its kernels for the processor at run time (docs/theory.md §3, "Dense LU").
set(BLA_VENDOR OpenBLAS)
find_package(LAPACK REQUIRED)
# The membranes' unsymmetric sparse tangent (structure/newton.cpp) through UMFPACK, Debian's
# SuiteSparse (libsuitesparse-dev), by Eigen's UmfPackSupport: 5.6x less CPU than Eigen's own
# SparseLU on a 40 x 40 structures grid (docs/theory.md §5, "The tangent's factorisation").
find_path(UMFPACK_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
# SuiteSparse_config: its memory functions, pointed at structure/detail/sparse_lu_memory.h.
find_library(UMFPACK_LIBRARY umfpack REQUIRED)
find_library(SUITESPARSECONFIG_LIBRARY suitesparseconfig REQUIRED)
add_library(telltale_umfpack INTERFACE)
target_include_directories(telltale_umfpack SYSTEM INTERFACE ${UMFPACK_INCLUDE_DIR})
target_link_libraries(telltale_umfpack INTERFACE ${UMFPACK_LIBRARY} ${SUITESPARSECONFIG_LIBRARY})

include(GNUInstallDirs)
enable_testing()

add_subdirectory(solver)
if(TELLTALE_BUILD_GUI)
  add_subdirectory(viz)
endif()
add_subdirectory(app)
if(TELLTALE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TELLTALE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(TELLTALE_FUZZ)
  add_subdirectory(fuzz)
endif()
add_subdirectory(installers)
