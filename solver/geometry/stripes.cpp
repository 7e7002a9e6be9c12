// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/stripes.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/constants.h"
#include "core/validation.h"

namespace telltale::geometry {
namespace {

constexpr double kDeg = constants::kDegToRad;

void validate_input(const StructuredGrid& g, double h) {
  Validator v;
  v.in_range("height_fraction", h, 0.0, 1.0);
  v.require(g.ni >= 3 && g.nj >= 2 && g.points_gff_m.size() == static_cast<size_t>(g.ni) * g.nj,
            "grid = " + std::to_string(g.ni) + " x " + std::to_string(g.nj) +
                ", violated constraint: ni >= 3, nj >= 2, points = ni * nj");
  for (size_t k = 0; v.ok() && k < g.points_gff_m.size(); ++k)
    v.require(g.points_gff_m[k].allFinite(),
              "grid vertex " + std::to_string(k % g.ni) + "," + std::to_string(k / g.ni) + " is not finite");
  v.throw_if_any();
}

// Fractional j-line (j - 1 + t, t in [0,1]) at fraction h of the luff column's arc length.
struct GridLine {
  int j;
  double t;
};
GridLine luff_line_at(const StructuredGrid& g, double h) {
  std::vector<double> s(static_cast<size_t>(g.nj), 0.0);
  for (int j = 1; j < g.nj; ++j) s[j] = s[j - 1] + (g.at(0, j) - g.at(0, j - 1)).norm();
  const double target = h * s.back();
  int j = 1;
  while (j < g.nj - 1 && s[j] < target) ++j;
  const double seg = s[j] - s[j - 1];
  return {j, seg > 0.0 ? std::clamp((target - s[j - 1]) / seg, 0.0, 1.0) : 0.0};
}

// A section in its chord frame: s along the chord from the luff, d the signed offset
// along the direction of the largest offset.
struct ChordFrame {
  std::vector<double> s, d;
};

ChordFrame chord_frame(const std::vector<Vec3>& p) {
  const Vec3 e1 = (p.back() - p.front()).normalized();
  Vec3 e2 = Vec3::Zero();
  double best = -1.0;
  for (const Vec3& q : p) {
    const Vec3 r = q - p.front();
    const Vec3 perp = r - r.dot(e1) * e1;
    if (perp.norm() > best) {
      best = perp.norm();
      e2 = perp;
    }
  }
  if (best > 0.0) e2.normalize();
  ChordFrame f;
  for (const Vec3& q : p) {
    f.s.push_back((q - p.front()).dot(e1));
    f.d.push_back((q - p.front()).dot(e2));
  }
  return f;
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

std::vector<Vec3> cut_section(const StructuredGrid& sail, double h) {
  validate_input(sail, h);
  std::vector<Vec3> p;
  p.reserve(static_cast<size_t>(sail.ni));
  const GridLine l = luff_line_at(sail, h);
  for (int i = 0; i < sail.ni; ++i) p.push_back((1.0 - l.t) * sail.at(i, l.j - 1) + l.t * sail.at(i, l.j));
  return p;
}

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
