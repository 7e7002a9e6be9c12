telltale_solver_library(structure
  SOURCES
    assembly.cpp
    fibre_mapping.cpp
    layouts.cpp
    material.cpp
    membrane_table.cpp
    membrane.cpp
    model.cpp
    network.cpp
    newton.cpp
    results.cpp
    sparse_lu_memory.cpp
    spec_validate.cpp
    structures_grid.cpp
  DEPS telltale::core
  PRIVATE_DEPS telltale_umfpack)
