# Boundary-layer tests (docs/validation.md C1-C4; the faces of the A3 sail; the viscous stage).
telltale_add_gtest(test_boundary_layer
  SOURCES flat_plate_test.cpp separation_test.cpp start_test.cpp sail_faces_test.cpp viscous_stage_test.cpp
  LIBS telltale::boundary_layer telltale::aero telltale::geometry telltale::wind telltale::coupling telltale::io
  LABELS solver)
telltale_internal_headers(test_boundary_layer coupling)  # the viscous stage's test runs the stages
