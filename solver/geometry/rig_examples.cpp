// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/rig_examples.h"

namespace telltale::geometry {
namespace {

// A cruising mould: deeper low, flatter and more open high, draft near 45%.
std::vector<MouldStation> main_stations() {
  return {{0.0, 0.08, 0.45, 0.0},
          {0.25, 0.11, 0.45, 3.0},
          {0.5, 0.12, 0.45, 6.0},
          {0.75, 0.11, 0.47, 10.0},
          {1.0, 0.08, 0.50, 15.0}};
}
std::vector<MouldStation> headsail_stations() {
  return {{0.0, 0.10, 0.40, 0.0}, {0.5, 0.12, 0.40, 6.0}, {1.0, 0.09, 0.45, 12.0}};
}

SailPlan mainsail(const std::string& name, double mast_x_m, double luff_m, double boom_m) {
  SailPlan s;
  s.name = name;
  s.tack_gff_m = Vec3(mast_x_m, 0.0, 1.8);  // boom height
  s.luff_input = LuffInput::kLengthAndRake;
  s.luff_length_m = luff_m;
  s.luff_rake_deg = 1.0;
  s.luff_curve_m = 0.02 * luff_m;  // mast bend
  s.foot_chord_m = boom_m;
  s.head_chord_m = 0.15 * boom_m;  // square-ish head
  s.roach_m = 0.06 * luff_m;
  s.sheeting_angle_deg = 2.0;
  s.stations = main_stations();
  s.camber_family = CamberFamily::kParabolic;
  return s;
}

SailPlan headsail(const std::string& name, const Vec3& tack, const Vec3& head, double foot_m,
                  double sheet_deg) {
  SailPlan s;
  s.name = name;
  s.tack_gff_m = tack;
  s.luff_input = LuffInput::kHeadPoint;
  s.head_gff_m = head;  // along the forestay, raked aft
  s.foot_chord_m = foot_m;
  s.head_chord_m = 0.08;                     // a headsail head is nearly a point; keep panels non-degenerate
  s.roach_m = -0.01 * (head - tack).norm();  // slightly hollow leech
  s.sheeting_angle_deg = sheet_deg;
  s.stations = headsail_stations();
  s.camber_family = CamberFamily::kParabolic;
  return s;
}

}  // namespace

Rig masthead_sloop_rig() {
  Rig r;
  r.sails.push_back(mainsail("main", 0.0, 14.0, 4.8));
  r.sails.push_back(headsail("genoa", Vec3(-4.5, 0.0, 1.0), Vec3(-0.3, 0.0, 16.5), 6.5, 9.0));
  return r;
}

Rig ketch_rig() {
  Rig r;
  r.sails.push_back(headsail("jib", Vec3(-6.0, 0.0, 1.5), Vec3(-0.5, 0.0, 20.0), 6.0, 10.0));
  r.sails.push_back(mainsail("main", 0.0, 17.0, 6.0));
  r.sails.push_back(mainsail("mizzen", 7.0, 11.0, 4.0));
  return r;
}

}  // namespace telltale::geometry
