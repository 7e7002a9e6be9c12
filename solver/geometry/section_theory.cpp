// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/section_theory.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "core/constants.h"
#include "core/validation.h"

namespace telltale::geometry {

namespace {
// Integral of (cos theta - 1) d theta from 0 to theta.
double primitive(double theta) {
  return std::sin(theta) - theta;
}
double theta_of(double x) {
  return std::acos(std::clamp(1.0 - 2.0 * x, -1.0, 1.0));
}
}  // namespace

double thin_aerofoil_zero_lift_angle_deg(const std::vector<Vec3>& section) {
  Validator v;
  v.require(section.size() >= 3, "section: " + std::to_string(section.size()) +
                                     " points, violated constraint: at least 3 points (luff to leech)");
  for (std::size_t k = 0; k < section.size(); ++k)
    v.require(section[k].allFinite(), "section point " + std::to_string(k) + " is not finite");
  v.throw_if_any();
  const Vec3 luff = section.front();
  const Vec3 chord_vec = section.back() - luff;
  const double chord = chord_vec.norm();
  v.positive("section chord", chord, " m");
  v.throw_if_any();
  const Vec3 e = chord_vec / chord;

  // The offset direction: that of the point farthest from the chord line.
  Vec3 n = Vec3::Zero();
  double largest = 0.0;
  for (const Vec3& p : section) {
    const Vec3 r = p - luff;
    const Vec3 d = r - r.dot(e) * e;
    if (d.norm() > largest) {
      largest = d.norm();
      n = d / largest;
    }
  }
  if (largest <= 1e-12 * chord) return 0.0;  // a flat plate: no camber, no zero-lift angle

  double alpha = 0.0;
  double x_prev = 0.0, y_prev = 0.0;
  for (std::size_t k = 1; k < section.size(); ++k) {
    const Vec3 r = section[k] - luff;
    const double x = r.dot(e) / chord;
    const double y = r.dot(n) / chord;
    if (x <= x_prev) {
      std::ostringstream os;
      os << "section point " << k << ": chordwise position x/c = " << x << ", violated constraint: x/c > "
         << x_prev << " (the point before it)";
      throw ValidationError({os.str()});
    }
    const double slope = (y - y_prev) / (x - x_prev);
    alpha -= slope * (primitive(theta_of(x)) - primitive(theta_of(x_prev))) / constants::kPi;
    x_prev = x;
    y_prev = y;
  }
  return alpha / constants::kDegToRad;
}

}  // namespace telltale::geometry
