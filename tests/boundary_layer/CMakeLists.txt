# Boundary-layer tests (docs/validation.md C1-C4).
telltale_add_gtest(test_boundary_layer
  SOURCES flat_plate_test.cpp separation_test.cpp start_test.cpp
  LIBS telltale::boundary_layer LABELS solver)
