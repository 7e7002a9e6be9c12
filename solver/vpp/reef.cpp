// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/reef.h"

#include <cmath>
#include <string>

namespace telltale::vpp {

geometry::SailPlan reefed_plan(const geometry::SailPlan& plan, double f) {
  Validator v;
  v.require(std::isfinite(f) && f > 0.0 && f <= 1.0,
            "reef luff factor = " + std::to_string(f) + ", violated constraint: 0 < factor <= 1");
  v.throw_if_any();
  const geometry::MouldSurface drawn(plan);  // validates the plan
  if (f == 1.0) return plan;
  const double v0 = 1.0 - f;
  geometry::SailPlan r = plan;
  const Vec3 tack = plan.tack_gff_m, head = plan.head_point_gff_m();
  r.luff_input = geometry::LuffInput::kHeadPoint;
  r.head_gff_m = tack + f * (head - tack);
  r.foot_chord_m = drawn.chord_m(v0);
  r.clew_height_fraction = 0.0;  // the reef's foot is the level reef line
  r.foot_round_m = 0.0;
  r.sheeting_angle_deg = plan.sheeting_angle_deg + drawn.twist_deg(v0);
  r.luff_curve_m = plan.luff_curve_m * f * f;
  r.roach_m = plan.roach_m * f * f;
  r.stations = {{0.0, drawn.camber_ratio(v0), drawn.draft_fraction(v0), 0.0}};
  for (const auto& st : plan.stations) {
    const double vp = (st.height_fraction - v0) / f;
    if (vp <= 1e-9) continue;
    // The drawn twist relative to the drawn foot, less the one at v0: relative to the new foot.
    const double rel = drawn.twist_deg(st.height_fraction) - drawn.twist_deg(v0);
    r.stations.push_back({vp, st.camber_ratio, st.draft_fraction, rel});
  }
  (void)geometry::MouldSurface(r);  // validates it (e.g. more than kMaxMouldStations stations)
  return r;
}

}  // namespace telltale::vpp
