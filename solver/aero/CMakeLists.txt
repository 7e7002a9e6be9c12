# Sail aerodynamics: the time-stepping vortex-ring lattice (method.md §3).
telltale_solver_library(aero
  SOURCES options.cpp
  DEPS telltale::core telltale::wind)
