telltale_solver_library(wind SOURCES placeholder.cpp DEPS telltale::core)
