# Velocity prediction: DSYHS hull resistance, ORC 2013 sail forces (or a best-trim
# table), steady equilibrium, polars, the trim optimiser (NLopt COBYLA, PRIVATE: no
# NLopt type in a public header). Coefficients and sources: docs/vpp.md.
find_package(NLopt REQUIRED CONFIG)
telltale_solver_library(vpp
  SOURCES boat.cpp boat_reader.cpp dsyhs.cpp resistance.cpp righting.cpp roots.cpp
          sail_force_source.cpp orc_sails.cpp sail_table.cpp equilibrium.cpp depower.cpp polar.cpp
          trim_optimizer.cpp trim_evaluator.cpp reef_search.cpp best_trim.cpp best_trim_cases.cpp
          project_vpp.cpp reef.cpp
  DEPS telltale::core telltale::geometry telltale::wind telltale::coupling telltale::io telltale::sweep
  PRIVATE_DEPS NLopt::nlopt)
# Front ends link telltale::solver; add this discipline to it (solver/CMakeLists.txt
# defines the bundle before adding this folder).
target_link_libraries(telltale_solver INTERFACE telltale::vpp)
