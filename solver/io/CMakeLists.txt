telltale_solver_library(io SOURCES placeholder.cpp DEPS telltale::core)
