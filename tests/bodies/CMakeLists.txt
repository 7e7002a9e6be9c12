# Thick bodies: meshes, panel influence, the Dirichlet solver and GMRES
# (docs/theory.md §3; docs/bodies.md for the validation numbers).
telltale_add_gtest(test_bodies
  SOURCES mesh_test.cpp hull_test.cpp influence_test.cpp gmres_test.cpp sphere_test.cpp
          spheroid_test.cpp mast_test.cpp bubble_test.cpp dalembert_test.cpp block_cancel_test.cpp
          separation_test.cpp base_flow_test.cpp hull_offsets_test.cpp
          lee_topside_test.cpp mast_separation_test.cpp
  LIBS telltale::bodies LABELS solver)
# The open wake's base pressure over its line (tens of seconds: heavy, as tests/coupling's).
telltale_add_gtest(test_bodies_heavy
  SOURCES open_wake_base_heavy_test.cpp
  LIBS telltale::bodies LABELS heavy)
