telltale_add_gtest(test_structure
  SOURCES
    a2_grid_density_test.cpp
  LIBS telltale::structure LABELS solver)
