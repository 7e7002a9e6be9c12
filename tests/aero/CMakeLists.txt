# Aerodynamics tests (docs/validation.md A1, A3, B1-B3).
telltale_add_gtest(test_aero
  SOURCES strip2d_test.cpp solver_api_test.cpp mirror_test.cpp lattice_convergence_test.cpp
          steady_mode_test.cpp treecode_test.cpp wake_merge_test.cpp divergence_test.cpp blocked_lu_test.cpp
          velocity_evaluator_test.cpp matrix_free_test.cpp flow_survey_test.cpp
  LIBS telltale::aero LABELS solver)
# Bodies beside the sails (docs/bodies.md): reaches the aero internals (ring potential).
telltale_add_gtest(test_aero_bodies
  SOURCES body_coupling_test.cpp
  LIBS telltale::aero LABELS solver)
telltale_internal_headers(test_aero_bodies aero)
# The default sloop with mast and hull over 200 steps: minutes (heavy, see below).
telltale_add_gtest(test_aero_sloop_bodies
  SOURCES sloop_bodies_test.cpp
  LIBS telltale::aero telltale::geometry LABELS heavy)
telltale_internal_headers(test_aero_sloop_bodies aero)
# Minutes, not seconds: skipped in the sanitizer pass (ctest -L solver -LE heavy).
# LABELS "solver;heavy" does not survive telltale_add_gtest -> gtest_discover_tests
# (the tests end up labelled "solver" only, so the ASan pass would run them); until that
# shared function is fixed, label them "heavy" alone: the release pass (no label filter)
# still runs them, the ASan pass skips them.
telltale_add_gtest(test_aero_heavy
  SOURCES heavy_test.cpp sloop_evaluator_heavy_test.cpp
  LIBS telltale::aero telltale::geometry LABELS heavy)
telltale_internal_headers(test_aero aero)
