// SPDX-License-Identifier: GPL-3.0-or-later
// Polar of a boat: the fastest trimmed equilibrium (depower.h) on a grid of true wind
// speeds and angles, and the optimum upwind VMG angle and speed per wind speed.
#pragma once
#include <filesystem>
#include <functional>
#include <vector>

#include "io/csv_writer.h"
#include "vpp/boat.h"
#include "vpp/depower.h"
#include "vpp/sail_force_source.h"

namespace telltale::vpp {

struct PolarOptions {
  std::vector<double> tws_kn = {6, 8, 10, 12, 14, 16, 18, 20};
  std::vector<double> twa_deg = {30, 35, 40, 45, 50, 55, 60, 65, 70, 75, 80, 85, 90};
  double vmg_twa_min_deg = 25.0;  ///< the VMG search bracket
  double vmg_twa_max_deg = 70.0;
  double vmg_twa_xtol_deg = 0.1;
  EquilibriumOptions equilibrium;
  DepowerOptions depower;
  Water water;
};

struct PolarPoint {
  double tws_kn = 0.0;
  double twa_deg = 0.0;
  TrimmedPoint point;
};

struct VmgPoint {
  double tws_kn = 0.0;
  bool found = false;
  double twa_deg = 0.0;
  double boat_speed_kn = 0.0;
  double vmg_kn = 0.0;
  double heel_deg = 0.0;
};

struct Polar {
  std::vector<PolarPoint> points;  ///< tws-major order
  std::vector<VmgPoint> vmg;       ///< one per tws
};

/// progress(done, total) after each point (grid points then VMG searches); may be empty.
Polar compute_polar(const Boat& boat, const SailForceSource& sails, const PolarOptions& options = {},
                    const std::function<void(int, int)>& progress = {});

/// One trimmed point (the unit of the polar, and of the bench).
TrimmedPoint polar_point(const EquilibriumSolver& solver, const Boat& boat, double tws_kn, double twa_deg,
                         const DepowerOptions& depower);

io::CsvTable polar_table(const Polar& polar);
io::CsvTable vmg_table(const Polar& polar);
/// Writes polar.csv and vmg.csv in `dir` (atomically, through io::write_csv).
void write_polar(const std::filesystem::path& dir, const Polar& polar);

}  // namespace telltale::vpp
