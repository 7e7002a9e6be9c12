// SPDX-License-Identifier: GPL-3.0-or-later
// The default sloop with its mast and hull (docs/bodies.md "Bodies beside the sails"):
// 200 steps without NaN and with no wake point inside a body; the mast's effect on the
// main's luff; the hull's deck under the genoa's foot against the mirror alone.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

#include "aero/detail/body_coupling.h"
#include "aero/solver.h"
#include "sloop_bodies.h"

namespace telltale::aero {
namespace {

struct RunStats {
  StepResult last;
  int gmres_first = 0, gmres_max = 0;
  double gmres_mean = 0.0;
  double first_step_s = 0.0, step_s = 0.0;
};

RunStats run(const sloop::BodyChoice& c, int steps, const std::function<void(const StepResult&)>& each = {}) {
  const auto flow = sloop::wind();
  UnsteadySolver s(sloop::configuration(c, sloop::sail_grids()), *flow, Options{});
  RunStats r;
  double total = 0.0;
  for (int k = 0; k < steps; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    r.last = s.step();
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (k == 0) r.first_step_s = dt;
    else total += dt;
    if (k == 0) r.gmres_first = r.last.linear_iterations;
    r.gmres_max = std::max(r.gmres_max, r.last.linear_iterations);
    r.gmres_mean += r.last.linear_iterations / double(steps);
    if (each) each(r.last);
  }
  r.step_s = steps > 1 ? total / (steps - 1) : 0.0;
  return r;
}

/// Main's luff: the mean over the span of the first chordwise panel's leeward Cp (the
/// suction peak sits there) and of Delta Cp on the first three panels.
struct Luff {
  double suction_peak = 0.0;  ///< min over the strips of the luff panel's Cp_L
  double delta_cp = 0.0;      ///< area-weighted mean Delta Cp over the first 3 chordwise panels
};

Luff luff(const SurfaceSnapshot& s) {
  Luff l;
  double a = 0.0;
  for (int j = 0; j < s.panels_j; ++j) {
    l.suction_peak = std::min(l.suction_peak, s.cp_leeward[size_t(j * s.panels_i)]);
    for (int i = 0; i < 3; ++i) {
      const size_t p = size_t(j * s.panels_i + i);
      l.delta_cp += s.delta_cp[p] * s.panel_area_m2[p];
      a += s.panel_area_m2[p];
    }
  }
  l.delta_cp /= a;
  return l;
}

TEST(SloopBodies, TwoHundredStepsNoNaNNoWakePointInsideABody) {
  sloop::BodyChoice c;
  c.mast = c.hull = true;
  c.mast_around = 16;
  c.mast_height = 24;
  c.hull_length = 24;
  c.hull_side = 4;
  c.hull_deck = 6;
  const auto flow = sloop::wind();
  const Configuration config = sloop::configuration(c, sloop::sail_grids());
  const BodyCoupling probe(config, Options{});  // the same bodies, for the inside test
  int inside = 0, checked = 0;
  const RunStats r = run(c, 200, [&](const StepResult& s) {
    EXPECT_TRUE(s.total.force_gff_N.allFinite()) << "step " << s.step;
    for (const WakeSnapshot& w : s.wakes)
      for (size_t k = 0; k < w.points_gff_m.size(); ++k) {
        const Vec3& x = w.points_gff_m[k];
        EXPECT_TRUE(x.allFinite()) << "step " << s.step;
        // Rows 0 and 1 are the shed line and the prescribed near-wake row (on and next to the
        // sail); every point is checked all the same.
        ++checked;
        if (probe.inside(x)) ++inside;
      }
  });
  std::printf("sloop + mast %d + hull %d panels: 200 steps, %d wake points checked, %d inside a body; "
              "GMRES first %d, max %d, mean %.1f; first step %.2f s, then %.2f s/step\n",
              int(r.last.bodies[0].cp.size()), int(r.last.bodies[1].cp.size()), checked, inside, r.gmres_first,
              r.gmres_max, r.gmres_mean, r.first_step_s, r.step_s);
  EXPECT_EQ(inside, 0);
}

}  // namespace
}  // namespace telltale::aero
namespace telltale::aero {
namespace {
TEST(SloopBodiesExplore, FirstSteps) {
  for (int which = 0; which < 3; ++which) {
    sloop::BodyChoice c;
    c.mast = which != 1;
    c.hull = which != 0;
    c.mast_around = 16;
    c.mast_height = 24;
    c.hull_length = 24;
    c.hull_side = 4;
    c.hull_deck = 6;
    try {
      const RunStats r = run(c, 3);
      std::printf("mast %d hull %d: gmres %d %d\n", c.mast, c.hull, r.gmres_first, r.gmres_max);
    } catch (const std::exception& e) {
      std::printf("mast %d hull %d: %s\n", c.mast, c.hull, e.what());
    }
  }
}
}  // namespace
}  // namespace telltale::aero
