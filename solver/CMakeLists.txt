# The physics library: no Qt, no VTK. One static library per discipline;
# telltale::solver bundles them for the front ends.
configure_file(core/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/telltale/version.h @ONLY)

# Each library's headers are staged into include folders of its own in the build tree, so
# that a library sees only the public headers of the libraries it links, and its internal
# headers (<library>/detail/*.h) are seen by itself and its own tests only:
#   <build>/include/<lib>/public/<lib>/*.h          PUBLIC include path
#   <build>/include/<lib>/private/<lib>/detail/*.h  PRIVATE include path (telltale_internal_headers)
# The links are remade at every configure (CONFIGURE_DEPENDS notices added or moved headers).
function(telltale_stage_headers target src_dir prefix)
  set(pub_root ${PROJECT_BINARY_DIR}/include/${prefix}/public)
  set(det_root ${PROJECT_BINARY_DIR}/include/${prefix}/private)
  file(REMOVE_RECURSE ${pub_root} ${det_root})
  file(MAKE_DIRECTORY ${pub_root}/${prefix} ${det_root}/${prefix}/detail)
  file(GLOB pub CONFIGURE_DEPENDS RELATIVE ${src_dir} ${src_dir}/*.h)
  file(GLOB det CONFIGURE_DEPENDS RELATIVE ${src_dir}/detail ${src_dir}/detail/*.h)
  foreach(h IN LISTS pub)
    file(CREATE_LINK ${src_dir}/${h} ${pub_root}/${prefix}/${h} SYMBOLIC)
  endforeach()
  foreach(h IN LISTS det)
    file(CREATE_LINK ${src_dir}/detail/${h} ${det_root}/${prefix}/detail/${h} SYMBOLIC)
  endforeach()
  target_include_directories(${target} PUBLIC ${pub_root} PRIVATE ${det_root})
  set_property(TARGET ${target} PROPERTY TELLTALE_DETAIL_INCLUDE ${det_root})
endfunction()

# telltale_internal_headers(TARGET lib...): lets a library's own tests or benchmark include
# its detail/ headers.
function(telltale_internal_headers target)
  foreach(lib IN LISTS ARGN)
    get_target_property(dir telltale_${lib} TELLTALE_DETAIL_INCLUDE)
    target_include_directories(${target} PRIVATE ${dir})
  endforeach()
endfunction()

# Helper: telltale_solver_library(NAME SOURCES ... DEPS ...)
function(telltale_solver_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(telltale_${name} STATIC ${ARG_SOURCES})
  add_library(telltale::${name} ALIAS telltale_${name})
  telltale_stage_headers(telltale_${name} ${CMAKE_CURRENT_SOURCE_DIR} ${name})
  target_include_directories(telltale_${name} PUBLIC ${PROJECT_BINARY_DIR}/solver/generated)
  target_link_libraries(telltale_${name} PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX ${ARG_DEPS}
                        PRIVATE ${ARG_PRIVATE_DEPS})
  set_target_properties(telltale_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()

add_subdirectory(core)
add_subdirectory(geometry)
add_subdirectory(wind)
add_subdirectory(boundary_layer)  # before bodies: a body's separation line from its layer
add_subdirectory(bodies)  # before aero: the lattice solves bodies beside the sails
add_subdirectory(aero)
add_subdirectory(structure)
add_subdirectory(coupling)
add_subdirectory(io)

add_library(telltale_solver INTERFACE)
add_library(telltale::solver ALIAS telltale_solver)
target_link_libraries(telltale_solver INTERFACE
  telltale::core telltale::geometry telltale::wind telltale::aero telltale::boundary_layer
  telltale::structure telltale::coupling telltale::io telltale::bodies)
add_subdirectory(sweep)  # after the bundle: sweep adds itself to telltale::solver
add_subdirectory(vpp)  # after the bundle: vpp adds itself to telltale::solver; after sweep, whose pool it uses
