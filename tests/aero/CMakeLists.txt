# Aerodynamics tests (validation.md A1, A3, B1-B3; issue 3).
telltale_add_gtest(test_aero
  SOURCES strip2d_test.cpp solver_api_test.cpp mirror_test.cpp
  LIBS telltale::aero LABELS solver)
# Minutes, not seconds: skipped in the sanitizer pass.
telltale_add_gtest(test_aero_heavy
  SOURCES heavy_test.cpp
  LIBS telltale::aero telltale::geometry LABELS "solver;heavy")
