telltale_add_gtest(test_structure
  SOURCES
    a2_grid_density_test.cpp
    a4_validation_membrane_test.cpp
    string_d1_test.cpp
    tension_only_test.cpp
    fibre_mapping_test.cpp
    batten_test.cpp
    bad_input_test.cpp
    solver_test.cpp
    structures_grid_test.cpp
    sparse_lu_memory_test.cpp
  LIBS telltale::structure LABELS solver)
# The tests reach the internals of the library they test (solver/CMakeLists.txt).
telltale_internal_headers(test_structure structure)
