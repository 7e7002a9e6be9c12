# Sail aerodynamics: the time-stepping vortex-ring lattice (docs/theory.md §3).
telltale_solver_library(aero
  SOURCES options.cpp options_table.cpp biot_savart.cpp lattice.cpp strip2d.cpp wake.cpp linear_solver.cpp
          system.cpp loads.cpp trefftz.cpp configuration.cpp solver_impl.cpp solver.cpp steady.cpp
          treecode.cpp treecode_expansion.cpp induced_velocity.cpp matrix_free.cpp body_coupling.cpp divergence_check.cpp sail_gap.cpp
          flow_survey.cpp
  DEPS telltale::core telltale::geometry telltale::wind telltale::bodies)
# The Biot-Savart kernels and the treecode's expansions are the hot path: let the SIMD loops vectorise (no errno from
# sqrt; the arguments are sums of squares, never negative).
set_source_files_properties(biot_savart.cpp treecode.cpp treecode_expansion.cpp PROPERTIES COMPILE_OPTIONS "-O3;-fno-math-errno")
