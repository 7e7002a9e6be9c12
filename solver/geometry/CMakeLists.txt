telltale_solver_library(geometry SOURCES placeholder.cpp DEPS telltale::core)
