# The 2-D integral boundary layer along a surface streamline (docs/theory.md §4).
telltale_solver_library(boundary_layer
  SOURCES closures.cpp options.cpp start.cpp step.cpp inverse.cpp march.cpp march_input.cpp
          sail_faces.cpp options_table.cpp sail_streamlines.cpp validation.cpp
          separation_model.cpp
  DEPS telltale::core telltale::geometry)
# The march's inner loop (the Newton solves and the closures in dual numbers): -O3 lets the
# tangent loops of detail/dual.h vectorise, -fno-math-errno makes sqrt one instruction. Neither
# changes a value (no fast-math, no FMA contraction on the baseline x86-64 target).
set_source_files_properties(step.cpp inverse.cpp march.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
