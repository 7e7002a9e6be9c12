# Onset flow: true / apparent wind with gradient (docs/theory.md §1).
telltale_solver_library(wind SOURCES wind.cpp wind_table.cpp DEPS telltale::core)
