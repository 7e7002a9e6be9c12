# Benchmarks for the hot paths: one program per discipline, <discipline>_bench.cpp.
# Run them by hand (they are not tests): build/bench/<name>_bench
find_package(benchmark REQUIRED)
foreach(b aero structure coupling viz bodies vpp boundary_layer sloop_wake)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${b}_bench.cpp)
    add_executable(${b}_bench ${b}_bench.cpp)
    target_link_libraries(${b}_bench PRIVATE telltale::solver benchmark::benchmark)
  endif()
endforeach()
# The coupled-step benchmark times the transfer internals (solver/CMakeLists.txt).
telltale_internal_headers(coupling_bench coupling)
# The treecode benchmark times the wake velocity evaluator (aero internals).
telltale_internal_headers(aero_bench aero)
# The wake-evaluator benchmark's calibrate mode times the treecode's plan (aero internals).
telltale_internal_headers(sloop_wake_bench aero)
# The boundary-layer, wake-evaluator and VPP benchmarks run the examples (the default sloop,
# the YD-40 boat). A definition of the one unit that reads it, not of the program: a -D with
# an absolute path is in the unit's ccache key, so a clone elsewhere recompiles that unit only.
foreach(b boundary_layer sloop_wake vpp)
  set_property(SOURCE ${b}_bench.cpp APPEND PROPERTY COMPILE_DEFINITIONS
               TELLTALE_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/resources/examples")
endforeach()
# The best-trim trim scan (docs/vpp.md §5.1c) runs the table's own evaluations (vpp internals).
add_executable(vpp_trim_scan vpp_trim_scan.cpp)
target_link_libraries(vpp_trim_scan PRIVATE telltale::solver)
telltale_internal_headers(vpp_trim_scan vpp)
