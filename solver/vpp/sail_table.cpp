// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/sail_table.h"

#include <cmath>
#include <string>

#include "core/constants.h"

namespace telltale::vpp {

Validator SailTable::validate(const std::vector<SailTableSlice>& slices, double area_m2) {
  Validator v;
  v.positive("sail_table.area_m2", area_m2, " m^2");
  v.require(!slices.empty(), "sail_table.slices is empty, violated constraint: at least 1 slice");
  for (size_t s = 0; s < slices.size(); ++s) {
    const std::string f = "sail_table.slices[" + std::to_string(s) + "]";
    v.positive(f + ".tws_mps", slices[s].tws_mps, " m/s");
    if (s > 0)
      v.require(slices[s].tws_mps > slices[s - 1].tws_mps, f + ".tws_mps, violated constraint: increasing");
    v.require(slices[s].rows.size() >= 2, f + ".rows has " + std::to_string(slices[s].rows.size()) +
                                              " rows, violated constraint: at least 2");
    for (size_t k = 0; k < slices[s].rows.size(); ++k) {
      const auto& r = slices[s].rows[k];
      const std::string g = f + ".rows[" + std::to_string(k) + "]";
      v.in_range(g + ".awa_deg", r.awa_deg, 0.0, 180.0, " deg");
      if (k > 0)
        v.require(r.awa_deg > slices[s].rows[k - 1].awa_deg, g + ".awa_deg, violated constraint: increasing");
      v.in_range(g + ".cd_viscous", r.cd_viscous, 0.0, 3.0);
      v.in_range(g + ".cd_induced", r.cd_induced, 0.0, 3.0);
      v.in_range(g + ".ce_height_m", r.ce_height_m, 0.0, 100.0, " m");
    }
  }
  return v;
}

SailTable::SailTable(std::vector<SailTableSlice> slices, double area_m2, SliceWind key)
    : area_m2_(area_m2), key_(key) {
  validate(slices, area_m2).throw_if_any();
  for (const auto& s : slices) {
    std::vector<double> a, cl, cdv, cdi, ce;
    for (const auto& r : s.rows) {
      a.push_back(r.awa_deg);
      cl.push_back(r.cl);
      cdv.push_back(r.cd_viscous);
      cdi.push_back(r.cd_induced);
      ce.push_back(r.ce_height_m);
    }
    curves_.push_back({s.tws_mps, {a, cl}, {a, cdv}, {a, cdi}, {a, ce}});
  }
}

SailCoefficients SailTable::at_slice(const Curves& c, double awa_deg) const {
  SailCoefficients out;
  out.cl = c.cl(awa_deg);
  out.cd_viscous = c.cdv(awa_deg);
  out.cd_induced = c.cdi(awa_deg);
  out.ce_height_m = c.ce(awa_deg);
  out.area_m2 = area_m2_;
  return out;
}

SailCoefficients SailTable::coefficients(const OperatingPoint& op, const SailTrim& trim) const {
  const ApparentWind w = apparent_wind(op.tws_mps, op.twa_rad, op.boat_speed_mps, op.heel_rad);
  const double awa_deg = std::abs(w.angle_rad) / constants::kDegToRad;
  const double speed = key_ == SliceWind::kApparent ? w.speed_mps : op.tws_mps;
  size_t hi = 0;
  while (hi < curves_.size() && curves_[hi].tws_mps < speed) ++hi;
  SailCoefficients c;
  if (hi == 0 || hi == curves_.size()) {
    c = at_slice(curves_[hi == 0 ? 0 : curves_.size() - 1], awa_deg);
  } else {
    const SailCoefficients a = at_slice(curves_[hi - 1], awa_deg), b = at_slice(curves_[hi], awa_deg);
    const double t = (speed - curves_[hi - 1].tws_mps) / (curves_[hi].tws_mps - curves_[hi - 1].tws_mps);
    c.cl = a.cl + t * (b.cl - a.cl);
    c.cd_viscous = a.cd_viscous + t * (b.cd_viscous - a.cd_viscous);
    c.cd_induced = a.cd_induced + t * (b.cd_induced - a.cd_induced);
    c.ce_height_m = a.ce_height_m + t * (b.ce_height_m - a.ce_height_m);
    c.area_m2 = area_m2_;
  }
  c.cl *= trim.flat;
  c.cd_induced *= trim.flat * trim.flat;
  return c;
}

}  // namespace telltale::vpp
