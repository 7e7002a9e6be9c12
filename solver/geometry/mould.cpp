// SPDX-License-Identifier: GPL-3.0-or-later
// MouldSurface S(u, v): luff line + horizontal chords, sheeting + twist, camber to leeward.
#include <algorithm>
#include <cmath>

#include "core/constants.h"
#include "geometry/sail.h"

namespace telltale::geometry {
namespace {

constexpr double kDeg = constants::kDegToRad;

MonotoneCubic station_curve(const std::vector<MouldStation>& st, double MouldStation::*field) {
  std::vector<double> x, y;
  for (const MouldStation& s : st) {
    x.push_back(s.height_fraction);
    y.push_back(s.*field);
  }
  return MonotoneCubic(std::move(x), std::move(y));
}

// Forward unit vector perpendicular to the luff in the plane of the luff and X.
Vec3 luff_forward(const Vec3& luff) {
  const Vec3 l = luff.normalized();
  const Vec3 aft = Vec3::UnitX() - Vec3::UnitX().dot(l) * l;
  return -aft.normalized();  // luff within 45 deg of vertical (validated): aft is nonzero
}

double roach_shape(RoachShape shape, double v) {
  return shape == RoachShape::kSine ? std::sin(constants::kPi * v) : 4.0 * v * (1.0 - v);
}

// z and slope of the family at (f, d), built on the stack (no allocation per point).
struct CamberSample {
  double z, slope;
};
CamberSample sample_camber(CamberFamily fam, double f, double d, SailcutFactors k, double x) {
  switch (fam) {
    case CamberFamily::kNacaA08: {
      const NacaA08MeanLine c(f);
      return {c.z(x), c.slope(x)};
    }
    case CamberFamily::kCircularArc: {
      const CircularArcCamber c(f);
      return {c.z(x), c.slope(x)};
    }
    case CamberFamily::kParabolic: {
      const ParabolicCamber c(f, d);
      return {c.z(x), c.slope(x)};
    }
    case CamberFamily::kSailcut: {
      const SailcutCamber c(f, k.leech_factor, k.luff_factor);
      return {c.z(x), c.slope(x)};
    }
  }
  return {0.0, 0.0};
}

}  // namespace

MouldSurface::MouldSurface(SailPlan plan, RigAttitude attitude)
    : plan_(std::move(plan)), attitude_(attitude) {
  Validator v = plan_.validate(plan_.name + ".");
  v.merge(attitude_.validate());
  v.throw_if_any();
  rotation_ = attitude_.rotation();
  head_m_ = plan_.head_point_gff_m();
  luff_curve_dir_ = luff_forward(head_m_ - plan_.tack_gff_m);
  camber_ = station_curve(plan_.stations, &MouldStation::camber_ratio);
  draft_ = station_curve(plan_.stations, &MouldStation::draft_fraction);
  twist_ = station_curve(plan_.stations, &MouldStation::twist_deg);
  kleech_ = station_curve(plan_.stations, &MouldStation::leech_factor);
  kluff_ = station_curve(plan_.stations, &MouldStation::luff_factor);
  {
    std::vector<double> x, y;
    for (const LeechOffset& o : plan_.leech_offsets) {
      x.push_back(o.height_fraction);
      y.push_back(o.offset_m);
    }
    leech_offset_ = MonotoneCubic(std::move(x), std::move(y));
  }
  // Roach is perpendicular to the straight leech line; along the (horizontal) chord
  // that is r / sin(psi), psi the angle between the leech line and the chord.
  const Vec3 leech = (head_m_ + plan_.head_chord_m * Vec3::UnitX()) -
                     (plan_.tack_gff_m + plan_.foot_chord_m * Vec3::UnitX());
  const double sin_psi = leech.normalized().cross(Vec3::UnitX()).norm();
  roach_factor_ = 1.0 / std::max(sin_psi, 0.2);  // psi < 11.5 deg would be a flat leech
  plain_ = plan_.plain();
  w_clew_ = plan_.clew_height_fraction;
  w_peak_ = plan_.peak_height_fraction();
  peak_m_ = plan_.peak_point_gff_m();
  for (int k = 0; k <= 100; ++k) {
    const double c = chord_m(k / 100.0);
    v.require(c > 1e-3, plan_.name + ".chord at height " + std::to_string(k / 100.0) + " = " +
                            std::to_string(c) + " m, violated constraint: > 0.001 m (check roach_m)");
  }
  for (int k = 1; k < 100 && w_peak_ > 1.0; ++k) {  // above the head: before the taper to the peak
    const double w = 1.0 + (w_peak_ - 1.0) * k / 100.0;
    const double c = chord_m(w) * (w_peak_ - 1.0) / (w_peak_ - w);
    v.require(c > 1e-3, plan_.name + ".chord above the head at height " + std::to_string(w) +
                            ", before its taper to the peak = " + std::to_string(c) +
                            " m, violated constraint: > 0.001 m (check head_chord_m, leech_offsets)");
  }
  v.throw_if_any();
}

Vec3 MouldSurface::luff_point_boat_m(double v) const {
  return plan_.tack_gff_m + v * (head_m_ - plan_.tack_gff_m) +
         plan_.luff_curve_m * 4.0 * v * (1.0 - v) * luff_curve_dir_;
}

double MouldSurface::chord_m(double v) const {
  // The roach spans the whole leech, up to the peak (w_peak_ is 1 without a gaff).
  const double roach = plan_.roach_m * roach_factor_ * roach_shape(plan_.roach_shape, v / w_peak_);
  if (v > 1.0) {  // up a gaff: the head chord and its offsets, tapering to nothing at the peak
    const double taper = std::max(0.0, (w_peak_ - v) / (w_peak_ - 1.0));
    return taper * (plan_.head_chord_m + roach + leech_offset_(v));
  }
  const double straight = plan_.foot_chord_m + (plan_.head_chord_m - plan_.foot_chord_m) * v;
  return straight + roach + leech_offset_(v);
}

double MouldSurface::camber_ratio(double v) const {
  return camber_(v);
}
double MouldSurface::draft_fraction(double v) const {
  if (plan_.camber_family == CamberFamily::kSailcut)
    return SailcutCamber::raw_max_x(leech_factor(v), luff_factor(v));
  return draft_(v);
}
double MouldSurface::leech_factor(double v) const {
  return kleech_(v);
}
double MouldSurface::luff_factor(double v) const {
  return kluff_(v);
}
double MouldSurface::twist_deg(double v) const {
  return twist_(v) - twist_(0.0);
}

Vec3 MouldSurface::point_boat(double u, double v) const {
  if (!plain_) {
    const Eigen::Vector2d f = flat_point(u, v);
    return mould_boat(f.x(), f.y());
  }
  const double th = chord_angle_deg(v) * kDeg;
  const Vec3 along(std::cos(th), std::sin(th), 0.0);
  const Vec3 lee(-std::sin(th), std::cos(th), 0.0);  // chord turned +90 deg about Z
  const CamberSample cs =
      sample_camber(plan_.camber_family, camber_(v), draft_(v), {kleech_(v), kluff_(v)}, u);
  return luff_point_boat_m(v) + chord_m(v) * (u * along + cs.z * lee);
}

Vec3 MouldSurface::point(double u, double v) const {
  return rotation_ * point_boat(std::clamp(u, 0.0, 1.0), std::clamp(v, 0.0, 1.0));
}

Vec3 MouldSurface::d_du(double u, double v) const {
  u = std::clamp(u, 0.0, 1.0);
  v = std::clamp(v, 0.0, 1.0);
  if (!plain_) {  // as d_dv: a difference (h = 1e-6)
    constexpr double h = 1e-6;
    const double lo = std::max(0.0, u - h), hi = std::min(1.0, u + h);
    return (point(hi, v) - point(lo, v)) / (hi - lo);
  }
  const double th = chord_angle_deg(v) * kDeg;
  const Vec3 along(std::cos(th), std::sin(th), 0.0);
  const Vec3 lee(-std::sin(th), std::cos(th), 0.0);
  const CamberSample cs =
      sample_camber(plan_.camber_family, camber_(v), draft_(v), {kleech_(v), kluff_(v)}, u);
  return rotation_ * (chord_m(v) * (along + cs.slope * lee));
}

Vec3 MouldSurface::d_dv(double u, double v) const {
  // Central difference inside, one-sided at the foot and head (h = 1e-6: truncation
  // ~1e-12 m, round-off ~1e-10 m on a 10 m sail).
  constexpr double h = 1e-6;
  const double lo = std::max(0.0, v - h), hi = std::min(1.0, v + h);
  return (point(u, hi) - point(u, lo)) / (hi - lo);
}

Vec3 MouldSurface::normal(double u, double v) const {
  return d_du(u, v).cross(d_dv(u, v)).normalized();
}

// ---- The general mould: a rising or rounded foot, a gaff (sail.h) ----------------------

double MouldSurface::height_m(double w) const {
  const double dz = head_m_.z() - plan_.tack_gff_m.z();
  if (w < 0.0) return plan_.tack_gff_m.z() + w * dz;
  if (w > 1.0) return head_m_.z() + (w - 1.0) * dz;
  return luff_point_boat_m(w).z();
}

Vec3 MouldSurface::pivot_boat_m(double w) const {
  const double dz = head_m_.z() - plan_.tack_gff_m.z();
  if (w < 0.0) return plan_.tack_gff_m + w * dz * Vec3::UnitZ();  // below the tack: straight down
  if (w > 1.0) return head_m_ + (w - 1.0) * dz * Vec3::UnitZ();   // above the head: straight up
  return luff_point_boat_m(w);
}

double MouldSurface::w_at_height(double z) const {
  const double z0 = plan_.tack_gff_m.z(), z1 = head_m_.z(), dz = z1 - z0;
  if (z <= z0) return (z - z0) / dz;
  if (z >= z1) return 1.0 + (z - z1) / dz;
  // Newton on the luff's height (linear but for the luff curve's small part in Z).
  double w = (z - z0) / dz;
  for (int k = 0; k < 30; ++k) {
    const double h = 1e-7;
    const double f = luff_point_boat_m(w).z() - z;
    const double df =
        (luff_point_boat_m(std::min(1.0, w + h)).z() - luff_point_boat_m(std::max(0.0, w - h)).z()) /
        (std::min(1.0, w + h) - std::max(0.0, w - h));
    const double step = f / df;
    w = std::clamp(w - step, 0.0, 1.0);
    if (std::abs(step) < 1e-15) break;
  }
  return w;
}

Eigen::Vector2d MouldSurface::gaff_flat_xz(double t) const {
  const Eigen::Vector2d head(head_m_.x(), head_m_.z()), peak(peak_m_.x(), peak_m_.z());
  const Eigen::Vector2d d = (peak - head).normalized();
  const Eigen::Vector2d up(-d.y(), d.x());  // the gaff's outward normal (up, forward)
  return head + t * (peak - head) + plan_.gaff_round_m * edge_round(t, plan_.gaff_round_position) * up;
}

double MouldSurface::forward_offset_m(double w) const {
  if (w <= 1.0 || plan_.gaff_length_m <= 0.0) return 0.0;
  // The gaff's point at this height (it rises all along: validated), by bisection.
  const double z = height_m(std::min(w, w_peak_));
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 60; ++k) {
    const double mid = 0.5 * (lo + hi);
    (gaff_flat_xz(mid).y() < z ? lo : hi) = mid;
  }
  return gaff_flat_xz(0.5 * (lo + hi)).x() - head_m_.x();
}

Eigen::Vector2d MouldSurface::flat_of(double x, double z) const {
  const double w = w_at_height(z);
  return {x - pivot_boat_m(w).x(), w};
}

Eigen::Vector2d MouldSurface::flat_point(double u, double v) const {
  u = std::clamp(u, 0.0, 1.0);
  v = std::clamp(v, 0.0, 1.0);
  if (plain_) return {u * chord_m(v), v};
  // The four edges in (xi, w): luff, leech (clew to peak), foot (tack to clew), head or gaff.
  const auto leech = [&](double t) {
    const double w = w_clew_ + t * (w_peak_ - w_clew_);
    return Eigen::Vector2d(forward_offset_m(w) + chord_m(w), w);
  };
  const Eigen::Vector2d clew = leech(0.0), peak = leech(1.0);
  const auto foot = [&](double t) {
    const Eigen::Vector2d tack(plan_.tack_gff_m.x(), plan_.tack_gff_m.z());
    const Vec3 c3 = pivot_boat_m(w_clew_) + clew.x() * Vec3::UnitX();
    const Eigen::Vector2d c(c3.x(), c3.z());
    const Eigen::Vector2d d = (c - tack).normalized();
    const Eigen::Vector2d down(d.y(), -d.x());
    const Eigen::Vector2d p =
        tack + t * (c - tack) + plan_.foot_round_m * edge_round(t, plan_.foot_round_position) * down;
    return flat_of(p.x(), p.y());
  };
  const auto top = [&](double t) {
    if (plan_.gaff_length_m <= 0.0) return Eigen::Vector2d(t * chord_m(1.0), 1.0);
    const Eigen::Vector2d g = gaff_flat_xz(t);
    return Eigen::Vector2d(g.x() - head_m_.x(),
                           1.0 + (g.y() - head_m_.z()) / (head_m_.z() - plan_.tack_gff_m.z()));
  };
  const auto at_end = [&](double t, double end, const Eigen::Vector2d& exact, auto f) {
    return t == end ? exact : f(t);  // the corners exactly, so the patch closes
  };
  const Eigen::Vector2d tack(0.0, 0.0), head(0.0, 1.0);
  const Eigen::Vector2d b = u == 0.0 ? tack : at_end(u, 1.0, clew, foot);
  const Eigen::Vector2d t = u == 0.0 ? head : at_end(u, 1.0, peak, top);
  const Eigen::Vector2d l(0.0, v);
  const Eigen::Vector2d r = leech(v);
  return (1.0 - v) * b + v * t + (1.0 - u) * l + u * r -
         ((1.0 - u) * (1.0 - v) * tack + u * (1.0 - v) * clew + (1.0 - u) * v * head + u * v * peak);
}

Vec3 MouldSurface::mould_boat(double xi, double w) const {
  // Below the tack the tack's chord, moved down (the stations may reach below the tack for a
  // foot round; they hold their end values beyond the first and last).
  const double th = chord_angle_deg(w) * kDeg;
  const Vec3 along(std::cos(th), std::sin(th), 0.0);
  const Vec3 lee(-std::sin(th), std::cos(th), 0.0);
  const double c = chord_m(std::max(w, 0.0));
  const double s = c > 1e-12 ? std::clamp((xi - forward_offset_m(std::max(w, 0.0))) / c, 0.0, 1.0) : 0.0;
  const CamberSample cs =
      sample_camber(plan_.camber_family, camber_(w), draft_(w), {kleech_(w), kluff_(w)}, s);
  return pivot_boat_m(w) + xi * along + c * cs.z * lee;
}

}  // namespace telltale::geometry
