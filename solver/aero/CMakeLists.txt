telltale_solver_library(aero SOURCES placeholder.cpp DEPS telltale::core)
