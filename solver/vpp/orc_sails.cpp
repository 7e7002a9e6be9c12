// SPDX-License-Identifier: GPL-3.0-or-later
// Tables: docs/vpp.md §1 (ORC VPP Documentation 2013; second source checked there).
#include "vpp/orc_sails.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/constants.h"

namespace telltale::vpp {
namespace {

using V = std::vector<double>;
const V kMainAwa = {0, 7, 9, 12, 28, 60, 90, 120, 150, 180};
const V kMainClHigh = {0, 0.948, 1.138, 1.250, 1.427, 1.269, 1.125, 0.838, 0.296, -0.112};
const V kMainCdHigh = {0.034, 0.017, 0.015, 0.015, 0.026, 0.113, 0.383, 0.969, 1.316, 1.345};
const V kMainClLow = {0, 0.862, 1.052, 1.164, 1.347, 1.239, 1.125, 0.838, 0.296, -0.112};
const V kMainCdLow = {0.043, 0.026, 0.023, 0.023, 0.033, 0.113, 0.383, 0.969, 1.316, 1.345};
const V kJibAwa = {7, 15, 20, 27, 50, 60, 100, 150, 180};
const V kJibClHigh = {0, 1.100, 1.475, 1.500, 1.430, 1.250, 0.400, 0, -0.100};
const V kJibClLow = {0, 1.000, 1.375, 1.450, 1.430, 1.250, 0.400, 0, -0.100};
const V kJibCd = {0.050, 0.032, 0.031, 0.037, 0.250, 0.350, 0.730, 0.950, 0.900};

// Centre of effort of each sail above its foot, as a fraction of its luff: the
// triangle's centroid (1/3) raised for the roach (an assumption of this model, not an
// ORC value).
constexpr double kCeFractionOfLuff = 0.39;

}  // namespace

OrcSailModel::OrcSailModel(const Rig& rig)
    : rig_(rig),
      main_cl_(kMainAwa, rig.high_curves ? kMainClHigh : kMainClLow),
      main_cd_(kMainAwa, rig.high_curves ? kMainCdHigh : kMainCdLow),
      jib_cl_(kJibAwa, rig.high_curves ? kJibClHigh : kJibClLow),
      jib_cd_(kJibAwa, kJibCd) {}

double OrcSailModel::phi_up_rad(double heel_rad) {
  const double phi_deg = std::abs(heel_rad) / constants::kDegToRad;
  return 10.0 * (phi_deg / 30.0) * (phi_deg / 30.0) * constants::kDegToRad;
}

double OrcSailModel::effective_span_factor(double roach, double fract, double overlap) {
  return 1.1 + 0.08 * (roach - 0.2) + 0.5 * (0.68 + 0.31 * fract + 0.075 * overlap - 1.10);
}

double OrcSailModel::twist_factor(double flat, double fract) {
  return 1.0 - 0.203 * (1.0 - flat) - 0.451 * (1.0 - flat) * (1.0 - fract);
}

SailCoefficients OrcSailModel::coefficients(const OperatingPoint& op, const SailTrim& trim) const {
  // The curves are read at the apparent wind angle of the heel phi_up, not the actual
  // heel: the crew re-trims the sheets as the boat heels (ORC 2013).
  const ApparentWind up = apparent_wind(op.tws_mps, op.twa_rad, op.boat_speed_mps, phi_up_rad(op.heel_rad));
  const double awa_deg = std::abs(up.angle_rad) / constants::kDegToRad;
  const double main_area = rig_.main_area_m2 * trim.reef * trim.reef;
  const double jib_area = rig_.jib_area_m2;
  const double area = main_area + jib_area;
  const double wm = main_area / area, wj = jib_area / area;
  const double clm = main_cl_(awa_deg), cdm = main_cd_(awa_deg);
  const double clj = jib_cl_(awa_deg), cdj = jib_cd_(awa_deg);
  const double cl_max = wm * clm + wj * clj;
  const double cdp = wm * cdm + wj * cdj;

  const double main_luff = rig_.p_m * trim.reef;
  const double z_main = rig_.freeboard_m + rig_.bas_m + kCeFractionOfLuff * main_luff;
  const double z_jib = rig_.freeboard_m + kCeFractionOfLuff * rig_.i_m;
  const double cm = std::hypot(clm, cdm), cj = std::hypot(clj, cdj), c = std::hypot(cl_max, cdp);
  // Heights weighted by each sail's share of the total force (as the ORC does).
  const double z_ce = c > 0.0 ? (wm * cm * z_main + wj * cj * z_jib) / c : wm * z_main + wj * z_jib;

  const double main_head = rig_.freeboard_m + rig_.bas_m + main_luff;
  const double jib_head = rig_.freeboard_m + rig_.i_m;
  const double rig_height = jib_head > main_head ? 0.5 * (main_head + jib_head) : main_head;
  const double heff = rig_height * effective_span_factor(rig_.roach, rig_.fractionality, rig_.overlap);

  SailCoefficients out;
  out.area_m2 = area;
  out.cl = cl_max * trim.flat;
  out.cd_viscous = cdp;
  out.cd_induced = out.cl * out.cl * area / (constants::kPi * heff * heff);
  out.ce_height_m = z_ce * twist_factor(trim.flat, rig_.fractionality);
  return out;
}

}  // namespace telltale::vpp
