// SPDX-License-Identifier: GPL-3.0-or-later
// The fixed wake of the steady mode (Options::mode = kSteady; docs/theory.md §3): trailing
// lines from every shed point along the local onset flow, all rings of a strip at its
// trailing-edge strength (so the whole wake is part of the influence matrix), optionally
// relaxed onto the local velocity.
#pragma once
#include <vector>

#include "aero/detail/wake.h"
#include "core/types.h"

namespace telltale::aero {

/// Length of the fixed wake in mean chords for a force tolerance: the wake's closing
/// (starting) vortex at distance L changes a section's lift by c / (2 L) (2-D thin-airfoil
/// theory; a finite span feels less, about c b / (4 L^2)), so L = c / (2 tol), capped at
/// 1e6 chords. With geometric rows the segments near the sail stay short.
double steady_wake_length_chords(double force_tolerance);

/// Distances from the shed line of the point rows 1..rows: the first `first_m`, then a
/// geometric progression ending at `length_m` (equal rows if that is shorter).
std::vector<double> steady_row_distances(double first_m, double length_m, int rows);

/// The straight wake of sail `L`: row k point j at shed_line[j] + distance[k-1] * dir[j]
/// (dir: unit local onset direction at shed point j), kept out of the surfaces.
Wake straight_wake(const SurfaceLattice& L, const std::vector<Vec3>& dir, const std::vector<double>& distance,
                   const SurfaceGuard& guard);

/// The fraction of the way to the re-marched lines a relaxation moves the wake. Measured on the
/// cambered AR-3 sail of tests/aero/steady_mode_test.cpp (CL 1.17054 in the limit): full steps
/// (1) overshoot, CL +7.7e-4, -2.1e-4, +1.0e-5 from the limit after 1, 2, 3 relaxations; 0.5
/// is monotone but is 1.4e-5 away after 5; 0.7: +5.0e-4, +4.1e-5, -1.1e-5.
inline constexpr double kSteadyWakeRelaxationFactor = 0.7;

/// One relaxation: each trailing line re-marched from its near-wake row (row 1, along the
/// onset flow as in a time step, stays), every row keeping its distance step, along the mean
/// velocity of the old segment's ends (`velocity` flat, as Wake::flat_points()); then every
/// point moved `factor` of the way from its old place to the re-marched one. Returns the
/// largest point move [m].
double relax_wake_lines(Wake& wake, const std::vector<Vec3>& velocity, const SurfaceGuard& guard,
                        double factor = kSteadyWakeRelaxationFactor);

/// Every ring of each strip to its trailing-edge strength te[j].
void set_steady_strengths(Wake& wake, const std::vector<double>& te);

}  // namespace telltale::aero
