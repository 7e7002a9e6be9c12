# Thick bodies (mast, hull): source + doublet panels, internal Dirichlet condition, GMRES
# (docs/theory.md §3).
telltale_solver_library(bodies
  SOURCES body_mesh.cpp panel.cpp shapes.cpp hull.cpp hull_offsets.cpp influence.cpp block_system.cpp blocked_lu.cpp
          checked_product.cpp
          surface_gradient.cpp body_solver.cpp bubble.cpp loads.cpp options_table.cpp
          separation.cpp mast_separation.cpp base_flow.cpp lee_topside.cpp
  DEPS telltale::core telltale::boundary_layer
  PRIVATE_DEPS LAPACK::LAPACK)
