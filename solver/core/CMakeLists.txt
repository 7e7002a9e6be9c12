telltale_solver_library(core SOURCES core.cpp grid_parameters.cpp)
