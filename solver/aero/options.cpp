// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/options.h"

#include <string>

namespace telltale::aero {

Validator Options::validate(const std::string& prefix) const {
  Validator v;
  const auto f = [&](const char* name) { return prefix + name; };
  v.in_range(f("wake_row_chords"), wake_row_chords, 0.01, 5.0);
  if (time_step_s) v.positive(f("time_step_s"), *time_step_s, " s");
  v.in_range(f("freeze_wake_after_steps"), freeze_wake_after_steps, 0, 1e9);
  v.in_range(f("max_wake_rows"), max_wake_rows, 1, 1e5);
  v.in_range(f("wake_standoff_fraction"), wake_standoff_fraction, 1e-4, 1.0);
  v.in_range(f("bound_core_fraction"), bound_core_fraction, 0.0, 0.5);
  v.in_range(f("wake_core_fraction"), wake_core_fraction, 0.0, 2.0);
  v.in_range(f("convection_core_fraction"), convection_core_fraction, 0.0, 2.0);
  v.in_range(f("wake_core_growth_per_chord"), wake_core_growth_per_chord, 0.0, 1.0);
  v.in_range(f("gmres_threshold_unknowns"), gmres_threshold_unknowns, 1, 1e7);
  v.in_range(f("gmres_tolerance"), gmres_tolerance, 1e-15, 1e-2);
  v.in_range(f("gmres_max_iterations"), gmres_max_iterations, 1, 10000);
  v.in_range(f("threads"), threads, 0, 1024);
  v.in_range(f("force_tolerance"), force_tolerance, 1e-12, 0.5);
  v.in_range(f("convergence_window"), convergence_window, 1, 1000);
  v.in_range(f("min_steps"), min_steps, 1, 1e6);
  v.in_range(f("divergence_speed_ratio"), divergence_speed_ratio, 2.0, 1e6);
  if (reference_area_m2) v.positive(f("reference_area_m2"), *reference_area_m2, " m^2");
  if (reference_height_m) v.in_range(f("reference_height_m"), *reference_height_m, 0.0, 1e4, " m");
  if (reference_speed_mps) v.positive(f("reference_speed_mps"), *reference_speed_mps, " m/s");
  v.in_range(f("air_density_kgm3"), air_density_kgm3, 0.01, 100.0, " kg/m^3");
  v.require(layout == LatticeLayout::kQuarterChordShift || layout == LatticeLayout::kUnshifted,
            f("layout") + " = " + std::to_string(static_cast<int>(layout)) +
                ", violated constraint: a LatticeLayout value");
  return v;
}

}  // namespace telltale::aero
