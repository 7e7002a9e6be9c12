// SPDX-License-Identifier: GPL-3.0-or-later
// The best-trim tests' check of a row's coefficients against its forces (docs/vpp.md §5).
#pragma once
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.h"
#include "vpp/best_trim.h"

namespace telltale::vpp::test {

// Lift is normal to the apparent wind and drag along it, in the horizontal plane (heel 0):
// drive = q S (CL sin b - CD cos b), side = q S (CL cos b + CD sin b). Identities of the
// convention, so to round-off (1e-9 of the force) plus the force's vertical part, none.
inline void expect_apparent_wind_convention(const BestTrimTable& t, const BestTrimRow& r) {
  const double q = 0.5 * constants::kRhoAir_kgm3 * r.aws_mps * r.aws_mps;
  const double b = r.awa_deg * constants::kDegToRad;
  const double qs = q * t.reference_area_m2;
  const double cd = r.cd_induced + r.cd_viscous;  // the whole drag: the lattice's and the wall shear's
  EXPECT_NEAR(r.drive_N, qs * (r.cl * std::sin(b) - cd * std::cos(b)), 1e-9 * qs) << r.awa_deg;
  EXPECT_NEAR(r.side_N, qs * (r.cl * std::cos(b) + cd * std::sin(b)), 1e-9 * qs) << r.awa_deg;
}

}  // namespace telltale::vpp::test
