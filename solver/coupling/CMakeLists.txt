# The coupled aero-structures loop (paper Figure 6, docs/theory.md §6) and the case description.
telltale_solver_library(coupling
  SOURCES case.cpp case_table.cpp transfer.cpp sail_model.cpp shape_carry.cpp stages.cpp convergence.cpp runner.cpp runner_snapshot.cpp metrics.cpp
          viscous_stage.cpp memory.cpp bodies_setup.cpp mast_bubble.cpp hull_base_flow.cpp
  DEPS telltale::core telltale::geometry telltale::wind telltale::aero telltale::structure
       telltale::boundary_layer)
