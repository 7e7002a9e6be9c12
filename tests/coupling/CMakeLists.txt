telltale_add_gtest(test_coupling
  SOURCES transfer_test.cpp friction_transfer_test.cpp metrics_test.cpp runner_test.cpp trim_carry_test.cpp viscous_stage_test.cpp viscous_run_test.cpp
          memory_test.cpp
          mast_bubble_test.cpp hull_offsets_run_test.cpp hull_lee_topside_run_test.cpp
  LIBS telltale::coupling telltale::io
  LABELS solver)
# Full-length validation runs (Test 2, the default sloop): tens of seconds each.
# LABELS "solver;heavy" does not survive telltale_add_gtest -> gtest_discover_tests (the
# list is split into property arguments and the tests end up labelled "solver" only), so,
# as tests/aero does, they are labelled "heavy" alone: the release pass runs them, the
# ASan pass (-L solver -LE heavy) skips them.
telltale_add_gtest(test_coupling_heavy
  SOURCES validation_runs_test.cpp hull_base_flow_test.cpp mast_bubble_sloop_heavy_test.cpp
  LIBS telltale::coupling telltale::io
  LABELS heavy)
# The tests reach the internals of the library they test (solver/CMakeLists.txt).
telltale_internal_headers(test_coupling coupling)
