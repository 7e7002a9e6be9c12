// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/stripes.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/constants.h"
#include "geometry/section.h"

namespace telltale::geometry {
namespace {

constexpr double kDeg = constants::kDegToRad;

// The section in its chord frame (section.h): s along the chord from the luff, d the
// signed offset along the direction of the largest offset.
struct ChordFrame {
  std::vector<double> s, d;
};

ChordFrame chord_frame(const std::vector<Vec3>& p) {
  SectionFrame f = section_frame(p);
  return {std::move(f.chordwise_m), std::move(f.offset_m)};
}

// Coefficients of d = a + b s + c s^2 through three points (Newton divided differences).
struct Quad {
  double a, b, c;
};
Quad parabola(double s0, double d0, double s1, double d1, double s2, double d2) {
  const double f01 = (d1 - d0) / (s1 - s0), f12 = (d2 - d1) / (s2 - s1);
  const double c = (f12 - f01) / (s2 - s0);
  const double b = f01 - c * (s0 + s1);
  return {d0 - b * s0 - c * s0 * s0, b, c};
}

void camber_and_draft(const ChordFrame& f, double chord, StripeSection& out) {
  const size_t k = static_cast<size_t>(std::max_element(f.d.begin(), f.d.end()) - f.d.begin());
  double s_max = f.s[k], d_max = f.d[k];
  if (k > 0 && k + 1 < f.d.size()) {
    const Quad q = parabola(f.s[k - 1], f.d[k - 1], f.s[k], f.d[k], f.s[k + 1], f.d[k + 1]);
    if (q.c < 0.0) {  // a true interior maximum: use the parabola's vertex
      const double sv = std::clamp(-q.b / (2 * q.c), f.s[k - 1], f.s[k + 1]);
      s_max = sv;
      d_max = q.a + q.b * sv + q.c * sv * sv;
    }
  }
  out.camber_percent = 100.0 * d_max / chord;
  out.draft_percent = 100.0 * s_max / chord;
}

void end_angles(const ChordFrame& f, StripeSection& out) {
  const size_t n = f.s.size();
  const Quad a = parabola(f.s[0], f.d[0], f.s[1], f.d[1], f.s[2], f.d[2]);
  out.entry_angle_deg = std::atan(a.b + 2 * a.c * f.s[0]) / kDeg;
  const Quad b = parabola(f.s[n - 3], f.d[n - 3], f.s[n - 2], f.d[n - 2], f.s[n - 1], f.d[n - 1]);
  out.exit_angle_deg = -std::atan(b.b + 2 * b.c * f.s[n - 1]) / kDeg;
}

double horizontal_angle_deg(const Vec3& chord) {
  return std::atan2(chord.y(), chord.x()) / kDeg;
}

}  // namespace

StripeSection analyse_stripe(const StructuredGrid& sail, double h) {
  StripeSection out;
  out.height_fraction = h;
  out.points_gff_m = cut_section(sail, h);
  const Vec3 chord = out.points_gff_m.back() - out.points_gff_m.front();
  out.chord_m = chord.norm();
  const Vec3 foot = sail.at(sail.ni - 1, 0) - sail.at(0, 0);
  if (out.chord_m < 1e-9 || foot.norm() < 1e-9) {
    out.status = StripeStatus::kDegenerateChord;
    return out;
  }
  const ChordFrame f = chord_frame(out.points_gff_m);
  camber_and_draft(f, out.chord_m, out);
  end_angles(f, out);
  out.chord_angle_deg = horizontal_angle_deg(chord);
  out.twist_deg = out.chord_angle_deg - horizontal_angle_deg(foot);
  return out;
}

std::vector<StripeSection> analyse_stripes(const StructuredGrid& sail, const std::vector<double>& hs) {
  std::vector<StripeSection> out;
  out.reserve(hs.size());
  for (double h : hs) out.push_back(analyse_stripe(sail, h));
  return out;
}

}  // namespace telltale::geometry
