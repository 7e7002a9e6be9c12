telltale_add_gtest(test_vpp
  SOURCES dsyhs_test.cpp sails_test.cpp equilibrium_test.cpp polar_test.cpp trim_optimizer_test.cpp
          boat_reader_test.cpp best_trim_test.cpp project_vpp_test.cpp reef_test.cpp sail_gap_test.cpp
  LIBS telltale::vpp
  LABELS solver)
# The tests reach the internals of the library they test (solver/CMakeLists.txt).
telltale_internal_headers(test_vpp vpp)
# The two-AWA table's properties checked on one table, the smoothness of the best trims
# across AWA, the reef search under a binding limit and the neighbour start with the heel
# limit binding: minutes of coupled runs (heavy; the label reasoning is in
# tests/aero/CMakeLists.txt).
telltale_add_gtest(test_vpp_heavy
  SOURCES best_trim_table_heavy_test.cpp best_trim_smooth_test.cpp reef_search_heavy_test.cpp
          neighbour_start_heavy_test.cpp
  LIBS telltale::vpp
  LABELS heavy)
telltale_internal_headers(test_vpp_heavy vpp)
