telltale_solver_library(core SOURCES core.cpp run.cpp)
