telltale_solver_library(core SOURCES core.cpp run.cpp grid_parameters.cpp huge_pages.cpp)
