# The physics library: no Qt, no VTK. One static library per discipline;
# telltale::solver bundles them for the front ends.
configure_file(core/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/telltale/version.h @ONLY)

# Helper: telltale_solver_library(NAME SOURCES ... DEPS ...)
function(telltale_solver_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(telltale_${name} STATIC ${ARG_SOURCES})
  add_library(telltale::${name} ALIAS telltale_${name})
  target_include_directories(telltale_${name} PUBLIC
    ${PROJECT_SOURCE_DIR}/solver ${PROJECT_BINARY_DIR}/solver/generated)
  target_link_libraries(telltale_${name} PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ${ARG_DEPS}
                        PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(telltale_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(wind)
add_subdirectory(aero)
add_subdirectory(boundary_layer)
add_subdirectory(structure)
add_subdirectory(coupling)
add_subdirectory(io)

add_library(telltale_solver INTERFACE)
add_library(telltale::solver ALIAS telltale_solver)
target_link_libraries(telltale_solver INTERFACE
  telltale::core telltale::geometry telltale::wind telltale::aero telltale::boundary_layer
  telltale::structure telltale::coupling telltale::io)
