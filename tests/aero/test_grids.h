// SPDX-License-Identifier: GPL-3.0-or-later
// Sail grids for the aero tests, built here (independent of the geometry module):
// vertical "sails" with a straight luff, chord along d = (cos theta, sin theta, 0),
// camber to leeward l = (-sin theta, cos theta, 0); i luff -> leech, j foot -> head, so
// dP/di x dP/dj = d x z = -l points to windward as an aero lifting surface requires.
#pragma once
#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "aero/configuration.h"
#include "core/types.h"
#include "section_lines.h"

namespace telltale::aero::test {

inline constexpr double kDeg = M_PI / 180.0;

/// A configuration of the named lifting surfaces, added in the order given.
inline Configuration surfaces(const std::vector<std::pair<std::string, StructuredGrid>>& named) {
  Configuration c;
  for (const auto& [name, grid] : named) c.add_lifting_surface(name, grid);
  return c;
}

/// Full-cosine spanwise values t_k = (1 - cos(pi k / n)) / 2 (docs/theory.md §2 aero grid).
inline double full_cosine(int k, int n) {
  return 0.5 * (1.0 - std::cos(M_PI * k / n));
}

struct SailShape {
  int n_chord = 30, n_span = 10;
  double z_foot_m = 0.0, span_m = 10.0;
  double theta_deg = 0.0;                 ///< chord direction from +X
  Vec3 tack_gff_m = Vec3::Zero();         ///< luff at the foot
  std::function<double(double)> chord_m;  ///< chord(v), v in [0, 1] foot -> head
  std::function<double(double)> le_offset_m = [](double) { return 0.0; };  ///< along d
  std::function<double(double)> camber = [](double) { return 0.0; };       ///< y/c(x/c)
  bool cosine_span = true;
};

inline StructuredGrid make_sail(const SailShape& s) {
  const double th = s.theta_deg * kDeg;
  const Vec3 d(std::cos(th), std::sin(th), 0.0), l(-std::sin(th), std::cos(th), 0.0);
  StructuredGrid g(s.n_chord + 1, s.n_span + 1);
  for (int j = 0; j <= s.n_span; ++j) {
    const double v = s.cosine_span ? full_cosine(j, s.n_span) : static_cast<double>(j) / s.n_span;
    const double c = s.chord_m(v);
    const Vec3 luff = s.tack_gff_m + Vec3(0, 0, s.z_foot_m + v * s.span_m) + s.le_offset_m(v) * d;
    for (int i = 0; i <= s.n_chord; ++i) {
      const double x = static_cast<double>(i) / s.n_chord;
      g.at(i, j) = luff + c * x * d + c * s.camber(x) * l;
    }
  }
  return g;
}

/// Rectangular flat or cambered wing standing on the water (or at z_foot), incidence
/// alpha to a wind along +X.
inline StructuredGrid rectangular_wing(int n_chord, int n_span, double chord, double span, double alpha_deg,
                                       double z_foot = 0.0, double arc_camber = 0.0) {
  SailShape s;
  s.n_chord = n_chord;
  s.n_span = n_span;
  s.span_m = span;
  s.z_foot_m = z_foot;
  s.theta_deg = -alpha_deg;
  s.chord_m = [chord](double) { return chord; };
  s.camber = [arc_camber](double x) { return circular_arc_y(x, arc_camber); };
  return make_sail(s);
}

/// Half of an elliptic wing (root on the water, semi-span b/2), straight quarter-chord
/// line, flat, incidence alpha to a wind along +X. With the mirror: the whole wing.
inline StructuredGrid elliptic_half_wing(int n_chord, int n_span, double aspect_ratio, double alpha_deg) {
  const double b = 2.0, c0 = 4.0 * b / (M_PI * aspect_ratio);  // area pi b c0 / 4 = b^2 / AR
  SailShape s;
  s.n_chord = n_chord;
  s.n_span = n_span;
  s.span_m = b / 2.0;
  s.theta_deg = -alpha_deg;
  s.chord_m = [c0](double v) { return c0 * std::sqrt(std::max(0.0, 1.0 - v * v)); };
  s.le_offset_m = [c0](double v) { return 0.25 * c0 * (1.0 - std::sqrt(std::max(0.0, 1.0 - v * v))); };
  // Spanwise v_j = sin(pi j / (2 n)): the whole (mirrored) wing has full-cosine spacing.
  StructuredGrid g(n_chord + 1, n_span + 1);
  const Vec3 d(std::cos(s.theta_deg * kDeg), std::sin(s.theta_deg * kDeg), 0.0);
  for (int j = 0; j <= n_span; ++j) {
    const double v = std::sin(M_PI * j / (2.0 * n_span));
    const double c = s.chord_m(v);
    for (int i = 0; i <= n_chord; ++i)
      g.at(i, j) = Vec3(0, 0, v * s.span_m) + (s.le_offset_m(v) + c * i / static_cast<double>(n_chord)) * d;
  }
  return g;
}

/// Validation A3 (paper Test 2): trapezoid, foot 1 m above the water, luff 10 m, chords
/// 5 m (foot) to 2 m (head), NACA a=0.8 mean line f/c 0.125 (c_li 1.841), sheeted at
/// 13.5 deg from +X (beta 25 deg gives 11.5 deg incidence). Grid 30 x 10 by default.
inline StructuredGrid paper_test2_grid(int n_chord = 30, int n_span = 10) {
  SailShape s;
  s.n_chord = n_chord;
  s.n_span = n_span;
  s.z_foot_m = 1.0;
  s.span_m = 10.0;
  s.theta_deg = 13.5;
  s.chord_m = [](double v) { return 5.0 - 3.0 * v; };
  const double cli = 1.841;
  s.camber = [cli](double x) { return naca_a_y(x, 0.8, cli); };
  return make_sail(s);
}

/// A jib whose leech overlaps the luff of a Test-2-like main on its leeward side, so that
/// the jib's wake passes the main. Main: paper_test2_grid. Jib: tack 4.5 m forward.
inline StructuredGrid overlapping_jib_grid(int n_chord = 20, int n_span = 8) {
  SailShape s;
  s.n_chord = n_chord;
  s.n_span = n_span;
  s.tack_gff_m = Vec3(-4.5, 0.0, 0.0);
  s.z_foot_m = 1.0;
  s.span_m = 8.0;
  s.theta_deg = 14.0;
  s.chord_m = [](double v) { return 5.8 - 5.0 * v; };  // clew 1.1 m aft of the main's tack
  s.le_offset_m = [](double v) { return 3.5 * v; };    // raked forestay
  s.camber = [](double x) { return naca_a_y(x, 0.8, 1.2); };
  return make_sail(s);
}

}  // namespace telltale::aero::test
