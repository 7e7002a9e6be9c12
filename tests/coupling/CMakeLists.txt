telltale_add_gtest(test_coupling
  SOURCES transfer_test.cpp metrics_test.cpp runner_test.cpp
  LIBS telltale::coupling telltale::io
  LABELS solver)
# Full-length validation runs (Test 2, the default sloop): minutes, not seconds.
telltale_add_gtest(test_coupling_heavy
  SOURCES validation_runs_test.cpp
  LIBS telltale::coupling telltale::io
  LABELS "solver;heavy")
