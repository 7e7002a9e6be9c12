// SPDX-License-Identifier: GPL-3.0-or-later
// The long circular-cylinder mast of the separation tests (tests/bodies/mast_separation_test.cpp
// and open_wake_base_heavy_test.cpp; docs/bodies.md "The separation line on the bubble's own
// flow"), with a real subcritical cylinder's measured figures.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "bodies/mast_separation.h"
#include "bodies/shapes.h"

namespace telltale::bodies::test {

constexpr double kDeg = 180.0 / M_PI;
// A real subcritical cylinder (Re_D 1e4-2e5): laminar separation at about 80-82 deg from
// the stagnation line (Achenbach 1968: 78-80 deg at Re 1e5), base Cp about -1.0 to -1.2
// (Roshko 1961; Achenbach 1968), lowest Cp about -1.2 near 70 deg (the wake lowers and
// moves forward the potential flow's -3 at 90 deg).
constexpr double kMeasuredSeparationDeg = 81.0, kMeasuredSeparationSpreadDeg = 2.0;
constexpr double kMeasuredBaseCpHigh = -1.0, kMeasuredBaseCpLow = -1.2;

struct LongMast {
  MastSpec spec;
  BodySolver solver;
  explicit LongMast(int n_around = 32) : spec(make(n_around)), solver({mast_mesh(spec)}, options()) {}
  static MastSpec make(int n_around) {
    MastSpec m;  // D 0.2 m, 4 m on the mirror: AR 40 with its image, the 2-D limit at mid-height
    m.height_m = 4.0;
    m.n_around = n_around;
    m.n_height = 24;
    return m;
  }
  static BodySolverOptions options() {
    BodySolverOptions o;
    o.mirror_z0 = true;
    return o;
  }
  SeparationFixedPoint run(const SeparationIteration& it) const {
    // 8 m/s: Re_D 1.1e5, subcritical; the bubble to 0.4 m (2 D) under the top
    return mast_separation_fixed_point(solver, 0, Vec3(8.0, 0.0, 0.0), spec.foot_gff_m, 0.5 * spec.height_m,
                                       spec.height_m - 0.4, it);
  }
  // The lowest Cp on the mid-height ring of the last flow.
  double ring_cp_min(const SeparationFixedPoint& f) const {
    std::vector<Vec3> c, n;
    for (const Panel& p : solver.panels(0)) c.push_back(p.centroid_gff_m), n.push_back(p.normal);
    double lo = 1e300;
    for (const auto& [t, p] : mast_ring(c, n, 0.5 * spec.height_m, Vec3::UnitX()))
      lo = std::min(lo, f.bubble.flow.bodies[0].cp[p]);
    return lo;
  }
};

}  // namespace telltale::bodies::test
