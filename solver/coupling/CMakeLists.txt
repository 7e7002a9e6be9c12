telltale_solver_library(coupling SOURCES placeholder.cpp DEPS telltale::core)
