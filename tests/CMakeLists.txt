# Test suites: one folder per solver discipline (named as in solver/), plus viz and app.
find_package(GTest REQUIRED)
include(GoogleTest)

# tests/common: the one scratch-folder helper (scratch.h; qt_scratch.h for the Qt tests),
# header-only, linked into every test target by telltale_add_gtest.
add_library(telltale_test_common INTERFACE)
target_include_directories(telltale_test_common INTERFACE ${PROJECT_SOURCE_DIR})

# Precompiled headers: a test unit parses gtest, Eigen, nlohmann/json and the standard library
# (json_reader_test.cpp at -O2, -ftime-report: parsing 5.2 s of 11.1 s without the PCH, 0.2 s
# of 5.3 s with it; the rest is code generation). Those headers are compiled once per build
# into one PCH (~9 s), and every test program reuses it (REUSE_FROM). GCC takes a PCH only
# when the code-generation flags match, so there are two owners: the plain solver-test flags,
# and those of the programs that link Qt (Qt adds -fPIC). Only third-party and standard
# headers go in: a test still has to include what it uses (scripts/tidy.sh compiles each
# changed unit without the PCH, so a missing include fails there). Project headers stay out,
# so scripts/check_includes.sh's boundaries see the same sources. A build without PCH:
# -DCMAKE_DISABLE_PRECOMPILE_HEADERS=ON.
set(telltale_test_pch_headers
  <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry> <nlohmann/json.hpp>
  <algorithm> <array> <chrono> <cmath> <cstdio> <cstdlib> <filesystem> <fstream> <functional>
  <iostream> <map> <memory> <optional> <regex> <set> <sstream> <string> <thread> <utility> <vector>)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_pch_owner.cpp
     CONTENT "// The owner of the test programs' precompiled header (tests/CMakeLists.txt).\n")
# ccache and PCH (man ccache, "Precompiled headers"): ccache caches a unit built with a GCC
# PCH included by -include (as CMake does) only with sloppiness pch_defines,time_macros. A hit
# hashes every include, the 190 MB .gch too (~0.8 s of CPU a unit, measured): the inode cache
# keeps that hash by inode and mtime, and a hit costs ~0.05 s again. GCC's .gch is not
# byte-reproducible, so the units hit only after a hit on the PCH itself (as in a rebuild
# from a warm cache; a changed third-party header recompiles everything anyway). Set for the
# test targets alone, through their launcher; without ccache nothing changes.
set(telltale_test_launcher)
if(CCACHE_PROGRAM)
  set(telltale_test_launcher ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros
      CCACHE_INODECACHE=true ${CCACHE_PROGRAM})
endif()
function(telltale_test_pch_owner name)
  add_library(${name} OBJECT ${CMAKE_CURRENT_BINARY_DIR}/test_pch_owner.cpp)
  target_link_libraries(${name} PRIVATE GTest::gtest Eigen3::Eigen nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX ${ARGN})
  target_precompile_headers(${name} PRIVATE ${telltale_test_pch_headers})
  if(telltale_test_launcher)
    set_target_properties(${name} PROPERTIES CXX_COMPILER_LAUNCHER "${telltale_test_launcher}")
  endif()
endfunction()
find_package(nlohmann_json 3 REQUIRED)
telltale_test_pch_owner(telltale_test_pch)
if(TELLTALE_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS Core)
  telltale_test_pch_owner(telltale_test_pch_qt Qt6::Core)
endif()

# telltale_add_gtest(NAME SOURCES ... LIBS ... LABELS ...)
# Each TEST becomes its own CTest entry; LABELS "solver" marks what the sanitizer pass runs.
function(telltale_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main telltale_test_common ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    TELLTALE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TELLTALE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  # The sanitizer pass runs only the tests labelled solver (scripts/test.sh: ctest -L solver
  # -LE heavy): in a TELLTALE_SANITIZE build the programs without that label (the heavy ones)
  # are neither built by default nor registered, which saves their compiles and links.
  if(TELLTALE_SANITIZE AND NOT "solver" IN_LIST ARG_LABELS)
    set_target_properties(${name} PROPERTIES EXCLUDE_FROM_ALL ON)
    return()
  endif()
  # The Qt programs reuse the -fPIC owner's PCH (the rule above).
  set(pch telltale_test_pch)
  if(TELLTALE_BUILD_GUI AND "${ARG_LIBS}" MATCHES "(^|;)(Qt6::|telltale::(viz|gui|gui_panels)(;|$))")
    set(pch telltale_test_pch_qt)
  endif()
  set_target_properties(${name} PROPERTIES PRECOMPILE_HEADERS_REUSE_FROM ${pch})
  if(telltale_test_launcher)
    set_target_properties(${name} PROPERTIES CXX_COMPILER_LAUNCHER "${telltale_test_launcher}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS "${ARG_LABELS}" ${ARG_PROPERTIES})
endfunction()

foreach(dir core geometry wind aero structure coupling io bodies vpp boundary_layer sweep cli viz app)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    if(dir STREQUAL "viz" OR dir STREQUAL "app")
      if(TELLTALE_BUILD_GUI)
        add_subdirectory(${dir})
      endif()
    else()
      add_subdirectory(${dir})
    endif()
  endif()
endforeach()
