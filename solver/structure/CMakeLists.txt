telltale_solver_library(structure SOURCES placeholder.cpp DEPS telltale::core)
