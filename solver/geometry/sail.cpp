// SPDX-License-Identifier: GPL-3.0-or-later
// SailPlan / RigAttitude / Rig validation and the paper's Test 2 sail.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/constants.h"
#include "geometry/sail.h"
#include "geometry/sail_table.h"

namespace telltale::geometry {
namespace {

constexpr double kDeg = constants::kDegToRad;
constexpr double kMaxLength_m = 200.0;  // a J-class main's luff is ~50 m: generous

bool finite(const Vec3& p) {
  return p.allFinite();
}

std::string fmt(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

// A station's or leech point's height: up to the head, or up to the peak on a gaff.
void check_height(const SailPlan& s, double h, const std::string& f, Validator& v) {
  const double top = s.peak_height_fraction();
  if (std::isfinite(top) && h > top)
    v.require(false, f + "height_fraction = " + fmt(h) + ", violated constraint: <= " + fmt(top) +
                         (s.gaff_length_m > 0.0 ? " (the peak's height fraction)"
                                                : " (the head; above 1 only up a gaff)"));
}

void validate_stations(const SailPlan& s, const std::string& pre, Validator& v) {
  const int n = static_cast<int>(s.stations.size());
  v.require(n >= 1 && n <= kMaxMouldStations,
            pre + "stations.size() = " + std::to_string(n) +
                ", violated constraint: 1 <= stations.size() <= " + std::to_string(kMaxMouldStations));
  for (int k = 0; k < n; ++k) {
    const MouldStation& st = s.stations[static_cast<size_t>(k)];
    const std::string f = pre + "stations[" + std::to_string(k) + "].";
    opt::check_fields(mould_station_table(), st, f, v);
    check_height(s, st.height_fraction, f, v);
    if (k > 0) {
      const double prev = s.stations[static_cast<size_t>(k - 1)].height_fraction;
      v.require(st.height_fraction > prev, f + "height_fraction = " + fmt(st.height_fraction) +
                                               ", violated constraint: > stations[" + std::to_string(k - 1) +
                                               "].height_fraction = " + fmt(prev) + " (strictly increasing)");
    }
  }
}

void validate_leech_offsets(const SailPlan& s, const std::string& pre, Validator& v) {
  const int n = static_cast<int>(s.leech_offsets.size());
  v.require(n <= kMaxLeechOffsets, pre + "leech_offsets.size() = " + std::to_string(n) +
                                       ", violated constraint: <= " + std::to_string(kMaxLeechOffsets));
  for (int k = 0; k < n; ++k) {
    const LeechOffset& o = s.leech_offsets[static_cast<size_t>(k)];
    const std::string f = pre + "leech_offsets[" + std::to_string(k) + "].";
    opt::check_fields(leech_offset_table(), o, f, v);
    check_height(s, o.height_fraction, f, v);
    if (k > 0) {
      const double prev = s.leech_offsets[static_cast<size_t>(k - 1)].height_fraction;
      v.require(o.height_fraction > prev, f + "height_fraction = " + fmt(o.height_fraction) +
                                              ", violated constraint: > leech_offsets[" +
                                              std::to_string(k - 1) + "].height_fraction = " + fmt(prev) +
                                              " (strictly increasing)");
    }
  }
}

void validate_luff(const SailPlan& s, const std::string& pre, Validator& v) {
  v.require(finite(s.tack_gff_m), pre + "tack_gff_m: violated constraint: finite coordinates");
  v.in_range(pre + "tack_gff_m.z", s.tack_gff_m.z(), 0.0, kMaxLength_m, " m");
  if (s.luff_input == LuffInput::kHeadPoint)
    v.require(finite(s.head_gff_m), pre + "head_gff_m: violated constraint: finite coordinates");
  const Vec3 luff = s.head_point_gff_m() - s.tack_gff_m;
  const double len = luff.norm();
  if (!std::isfinite(len) || len < 0.1) {
    v.require(false, pre + "luff length = " + fmt(len) + " m, violated constraint: >= 0.1 m");
    return;
  }
  // The chord is horizontal from the luff: a luff within 45 deg of vertical keeps the
  // (u, v) map regular and the luff curve direction defined.
  const double from_vertical_deg = std::acos(std::clamp(luff.z() / len, -1.0, 1.0)) / kDeg;
  v.in_range(pre + "luff angle from vertical", from_vertical_deg, 0.0, 45.0, " deg");
  v.in_range(pre + "luff_curve_m", s.luff_curve_m, -0.1 * len, 0.1 * len, " m");
}

// The ranges of single fields are in sail_table.cpp; these rules relate fields.
void validate_planform(const SailPlan& s, const std::string& pre, Validator& v) {
  const double len = (s.head_point_gff_m() - s.tack_gff_m).norm();
  if (!std::isfinite(len) || len < 0.1) return;
  v.in_range(pre + "roach_m", s.roach_m, -0.05 * len, 0.3 * len, " m");
  // A foot or gaff round within a quarter of the edge (beyond that the edge folds back).
  const double foot_len = std::max(s.foot_chord_m, 1e-3);  // of the order of the foot
  v.in_range(pre + "foot_round_m", s.foot_round_m, -0.25 * foot_len, 0.25 * foot_len, " m");
  if (s.gaff_length_m > 0.0) {
    v.in_range(pre + "gaff_round_m", s.gaff_round_m, -0.25 * s.gaff_length_m, 0.25 * s.gaff_length_m, " m");
    // The chords above the head run from the gaff to the leech: the gaff must rise all along
    // it (its lowest point's rise over 100 steps at least 0.5 mm: Sailcut lifts a level gaff
    // by 1 mm), so the peak is above the head.
    const Vec3 head = s.head_point_gff_m(), peak = s.peak_point_gff_m();
    const Vec3 d = peak - head;
    const double dx = d.x() / d.norm();
    double min_slope = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 100; ++k) {  // dz/dt of head + t d + r R(t) n, n = (-dz, dx) up
      const double t = k / 100.0;
      min_slope =
          std::min(min_slope, d.z() + s.gaff_round_m * edge_round_slope(t, s.gaff_round_position) * dx);
    }
    v.require(d.z() >= 0.0005 && min_slope >= 0.0005,
              pre + "gaff_angle_deg = " + fmt(s.gaff_angle_deg) + " deg, gaff_round_m = " +
                  fmt(s.gaff_round_m) + " m: the gaff rises " + fmt(d.z()) + " m to the peak (least slope " +
                  fmt(min_slope) + " m), violated constraint: rises at least 0.0005 m, everywhere along it");
  }
}

}  // namespace

Vec3 SailPlan::head_point_gff_m() const {
  if (luff_input == LuffInput::kHeadPoint) return head_gff_m;
  const double r = luff_rake_deg * kDeg;
  return tack_gff_m + luff_length_m * Vec3(std::sin(r), 0.0, std::cos(r));
}

Vec3 SailPlan::peak_point_gff_m() const {
  const Vec3 head = head_point_gff_m();
  if (gaff_length_m <= 0.0) return head;
  // The luff's angle from vertical in the X-Z plane, plus the gaff's angle, turned aft (+X).
  const Vec3 luff = head - tack_gff_m;
  const double a = std::atan2(luff.x(), luff.z()) + gaff_angle_deg * kDeg;
  return head + gaff_length_m * Vec3(std::sin(a), 0.0, std::cos(a));
}

double SailPlan::peak_height_fraction() const {
  if (gaff_length_m <= 0.0) return 1.0;
  const Vec3 head = head_point_gff_m();
  return 1.0 + (peak_point_gff_m().z() - head.z()) / (head.z() - tack_gff_m.z());
}

bool SailPlan::plain() const {
  return clew_height_fraction == 0.0 && foot_round_m == 0.0 && gaff_length_m <= 0.0;
}

double edge_round(double t, double position) {
  const double p = std::clamp(position, 0.01, 0.99);
  if (t <= 0.0 || t >= 1.0) return 0.0;
  const double x = t > p ? (t - p) / (1.0 - p) : 1.0 - t / p;
  return 1.0 - x * x;
}

double edge_round_slope(double t, double position) {
  const double p = std::clamp(position, 0.01, 0.99);
  t = std::clamp(t, 0.0, 1.0);
  return t > p ? -2.0 * (t - p) / ((1.0 - p) * (1.0 - p)) : 2.0 * (1.0 - t / p) / p;
}

Validator SailPlan::validate(const std::string& prefix) const {
  Validator v;
  v.require(!name.empty(), prefix + "name = \"\", violated constraint: non-empty");
  opt::check_fields(sail_plan_table(), *this, prefix, v);
  validate_luff(*this, prefix, v);
  validate_planform(*this, prefix, v);
  validate_stations(*this, prefix, v);
  validate_leech_offsets(*this, prefix, v);
  return v;
}

Validator RigAttitude::validate(const std::string& prefix) const {
  Validator v;
  opt::check_fields(rig_attitude_table(), *this, prefix, v);
  return v;
}

Eigen::Matrix3d RigAttitude::rotation() const {
  const Eigen::Matrix3d heel = Eigen::AngleAxisd(-heel_deg * kDeg, Vec3::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(leeway_deg * kDeg, Vec3::UnitZ()).toRotationMatrix();
  return heel * yaw;
}

Vec3 RigAttitude::to_gff(const Vec3& p_boat_m) const {
  return rotation() * p_boat_m;
}

Validator Rig::validate() const {
  Validator v;
  v.require(!sails.empty(), "rig.sails.size() = 0, violated constraint: >= 1");
  for (size_t k = 0; k < sails.size(); ++k)
    v.merge(sails[k].validate("rig.sails[" + std::to_string(k) + "]."));
  v.merge(attitude.validate("rig.attitude."));
  return v;
}

std::vector<MouldSurface> Rig::mould_surfaces() const {
  validate().throw_if_any();
  std::vector<MouldSurface> out;
  out.reserve(sails.size());
  for (const SailPlan& s : sails) out.emplace_back(s, attitude);
  return out;
}

SailPlan paper_test2_sail() {
  SailPlan s;  // paper, "Aero-Structures Verification Exercises", Test 2 (validation A3)
  s.name = "test2";
  s.tack_gff_m = Vec3(0.0, 0.0, 1.0);  // foot raised 1 m above the reflection plane
  s.luff_input = LuffInput::kHeadPoint;
  s.head_gff_m = Vec3(0.0, 0.0, 11.0);  // vertical luff, 10 m
  s.foot_chord_m = 5.0;
  s.head_chord_m = 2.0;
  s.roach_m = 0.0;
  s.sheeting_angle_deg = 13.5;
  s.camber_family = CamberFamily::kNacaA08;
  s.stations = {{0.0, 0.125, 0.5, 0.0}, {0.5, 0.125, 0.5, 0.0}, {1.0, 0.125, 0.5, 0.0}};
  return s;
}

}  // namespace telltale::geometry
