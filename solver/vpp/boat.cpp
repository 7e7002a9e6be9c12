// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/boat.h"

#include <cmath>
#include <sstream>

namespace telltale::vpp {
namespace {

void validate_hull(const Hull& h, Validator& v) {
  v.in_range("hull.lwl_m", h.lwl_m, 1.0, 100.0, " m");
  v.in_range("hull.bwl_m", h.bwl_m, 0.2, 30.0, " m");
  v.in_range("hull.tc_m", h.tc_m, 0.02, 5.0, " m");
  v.positive("hull.volume_m3", h.volume_m3, " m^3");
  v.in_range("hull.lcb_fraction", h.lcb_fraction, 0.3, 0.7);
  v.in_range("hull.lcf_fraction", h.lcf_fraction, 0.3, 0.7);
  v.in_range("hull.cp", h.cp, 0.3, 0.9);
  v.in_range("hull.cm", h.cm, 0.3, 1.0);
  v.positive("hull.waterplane_area_m2", h.waterplane_area_m2, " m^2");
  v.in_range("hull.wetted_area_m2", h.wetted_area_m2, 0.0, 5000.0, " m^2");
  if (h.waterplane_area_m2 > 0.0)
    v.require(h.waterplane_area_m2 <= h.lwl_m * h.bwl_m,
              "hull.waterplane_area_m2 = " + std::to_string(h.waterplane_area_m2) +
                  " m^2, violated constraint: hull.waterplane_area_m2 <= lwl_m * bwl_m");
}

void validate_foil(const std::string& name, const Foil& f, bool keel, Validator& v) {
  v.in_range(name + ".span_m", f.span_m, 0.05, 10.0, " m");
  v.in_range(name + ".root_chord_m", f.root_chord_m, 0.05, 10.0, " m");
  v.in_range(name + ".tip_chord_m", f.tip_chord_m, 0.0, 10.0, " m");
  v.in_range(name + ".thickness_ratio", f.thickness_ratio, 0.02, 0.3);
  if (keel) {
    v.positive(name + ".volume_m3", f.volume_m3, " m^3");
    v.in_range(name + ".cb_depth_below_hull_m", f.cb_depth_below_hull_m, 0.0, f.span_m, " m");
  }
}

void validate_rig(const Rig& r, Validator& v) {
  v.in_range("rig.p_m", r.p_m, 1.0, 80.0, " m");
  v.in_range("rig.e_m", r.e_m, 0.3, 30.0, " m");
  v.in_range("rig.i_m", r.i_m, 0.0, 80.0, " m");
  v.in_range("rig.j_m", r.j_m, 0.0, 30.0, " m");
  v.in_range("rig.bas_m", r.bas_m, 0.0, 10.0, " m");
  v.in_range("rig.freeboard_m", r.freeboard_m, 0.1, 10.0, " m");
  v.positive("rig.main_area_m2", r.main_area_m2, " m^2");
  v.in_range("rig.jib_area_m2", r.jib_area_m2, 0.0, 5000.0, " m^2");
  v.in_range("rig.roach", r.roach, -0.2, 2.0);
  v.in_range("rig.fractionality", r.fractionality, 0.5, 1.0);
  v.in_range("rig.overlap", r.overlap, 0.5, 2.0);
  v.in_range("rig.windage_cda_m2", r.windage_cda_m2, 0.0, 1000.0, " m^2");
}

void validate_stability(const Stability& s, Validator& v) {
  v.in_range("stability.max_heel_deg", s.max_heel_deg, 5.0, 60.0, " deg");
  if (s.gz_deg_m.empty()) {
    v.positive("stability.rm_per_deg_Nm", s.rm_per_deg_Nm, " N m/deg");
    return;
  }
  v.require(s.gz_deg_m.size() >= 3, "stability.gz_deg_m has " + std::to_string(s.gz_deg_m.size()) +
                                        " points, violated constraint: at least 3");
  for (size_t k = 0; k < s.gz_deg_m.size(); ++k) {
    const std::string f = "stability.gz_deg_m[" + std::to_string(k) + "]";
    v.in_range(f + ".heel", s.gz_deg_m[k].first, 0.0, 90.0, " deg");
    v.in_range(f + ".gz", s.gz_deg_m[k].second, -1.0, 10.0, " m");
    if (k > 0)
      v.require(s.gz_deg_m[k].first > s.gz_deg_m[k - 1].first,
                f + ".heel, violated constraint: heel angles strictly increasing");
  }
  if (!s.gz_deg_m.empty())
    v.require(s.gz_deg_m.back().first >= s.max_heel_deg,
              "stability.gz_deg_m ends at " + std::to_string(s.gz_deg_m.back().first) +
                  " deg, violated constraint: the GZ curve reaches stability.max_heel_deg");
}

void range_warning(std::vector<std::string>& w, const std::string& field, double value, double lo,
                   double hi) {
  if (value >= lo && value <= hi) return;
  std::ostringstream os;
  os << field << " = " << value << ", outside the DSYHS range " << lo << " <= " << field << " <= " << hi
     << ": the resistance regressions extrapolate";
  w.push_back(os.str());
}

}  // namespace

Validator validate(const Boat& boat) {
  Validator v;
  validate_hull(boat.hull, v);
  validate_foil("keel", boat.keel, true, v);
  validate_foil("rudder", boat.rudder, false, v);
  validate_rig(boat.rig, v);
  validate_stability(boat.stability, v);
  v.in_range("clr_depth_m", boat.clr_depth_m, 0.0, boat.total_draught_m() + 1e-9, " m");
  return v;
}

std::vector<std::string> dsyhs_range_warnings(const Boat& boat) {
  // The ranges of the DSYHS models (Keuning & Katgert 2008), docs/vpp.md §2.
  const Hull& h = boat.hull;
  std::vector<std::string> w;
  range_warning(w, "hull.lwl_m / hull.bwl_m", h.lwl_m / h.bwl_m, 2.73, 5.88);
  range_warning(w, "hull.bwl_m / hull.tc_m", h.bwl_m / h.tc_m, 2.46, 19.38);
  range_warning(w, "hull.lwl_m / hull.volume_m3^(1/3)", h.lwl_m / std::cbrt(h.volume_m3), 4.34, 8.5);
  range_warning(w, "hull.lcb_fraction", h.lcb_fraction, 0.500, 0.582);
  range_warning(w, "hull.lcf_fraction", h.lcf_fraction, 0.518, 0.595);
  range_warning(w, "hull.cp", h.cp, 0.52, 0.60);
  range_warning(w, "hull.cm", h.cm, 0.65, 0.79);
  return w;
}

}  // namespace telltale::vpp
