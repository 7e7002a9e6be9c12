# Boundary-layer tests (docs/validation.md C1-C4; the faces of the A3 sail).
telltale_add_gtest(test_boundary_layer
  SOURCES flat_plate_test.cpp separation_test.cpp start_test.cpp sail_faces_test.cpp validation_test.cpp
          threads_test.cpp separation_model_test.cpp dual_closures_test.cpp
  LIBS telltale::boundary_layer telltale::aero telltale::geometry telltale::wind LABELS solver)
# The dual-number closures are internal (boundary_layer/detail).
telltale_internal_headers(test_boundary_layer boundary_layer)
# Every example with the layer on (coupled ones a few steps into relaxation): tens of
# seconds, labelled heavy alone (see tests/aero/CMakeLists.txt for why not "solver;heavy").
telltale_add_gtest(test_boundary_layer_examples
  SOURCES examples_test.cpp
  LIBS telltale::solver LABELS heavy)
