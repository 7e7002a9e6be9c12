// SPDX-License-Identifier: GPL-3.0-or-later
// Validation A1 and B1 (docs/validation.md) with the 2-D strip mode of the lattice
// (aero/strip2d.h: the infinitely long strip, the same LayoutRule as the 3-D lattice).
#include "aero/strip2d.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "section_lines.h"

namespace telltale::aero {
namespace {

std::vector<Eigen::Vector2d> arc(int n, double f) {
  return test::section_line(n, [f](double x) { return test::circular_arc_y(x, f); });
}

struct ArcCase {
  double f, alpha_deg, cl, cm_le;  // validation A1 (Joukowski, exact)
};

// Validation A1: exact values for the circular arc. The standard 1/4-3/4 lattice is
// second order in 1/n: 0.1% on Cl and 0.5% on Cm_LE are the acceptance limits (second-order error at n =
// 20-40); the errors obtained are ~0.005% and ~0.1% at n = 20.
TEST(StripA1, CircularArcTenPercentAtFiveDegreesShiftedLattice) {
  for (int n : {20, 30, 40}) {
    const Strip2dResult r = solve_strip_2d(arc(n, 0.1), 5.0, LatticeLayout::kQuarterChordShift);
    std::printf("A1 f/c 0.1 alpha 5 n %d: Cl %.5f (exact 1.79947), Cm_LE %.5f (exact -0.76777), Cd %.1e\n", n,
                r.Cl, r.Cm_le, r.Cd);
    EXPECT_NEAR(r.Cl, 1.79947, 1e-3 * 1.79947) << "n = " << n;
    EXPECT_NEAR(r.Cm_le, -0.76777, 5e-3 * 0.76777) << "n = " << n;
    // Kutta-Joukowski with the velocity of all other vortices: the mutual forces cancel
    // in pairs, so the potential drag is zero to round-off (paper, Figure 2 discussion).
    EXPECT_NEAR(r.Cd, 0.0, 1e-13);
  }
}

TEST(StripA1, OtherIncidencesAndCamber) {
  const ArcCase cases[] = {{0.1, 0.0, 1.25664, -0.62832},
                           {0.1, 2.0, 1.47515, -0.68491},
                           {0.1, 8.0, 2.11886, -0.84738},
                           {0.1, 10.0, 2.32861, -0.89821},
                           {0.05, 5.0, 1.17354, -0.45071}};
  for (const ArcCase& c : cases) {
    const Strip2dResult r = solve_strip_2d(arc(30, c.f), c.alpha_deg, LatticeLayout::kQuarterChordShift);
    // Same limits as above (second-order lattice, n = 30).
    EXPECT_NEAR(r.Cl, c.cl, 1e-3 * c.cl) << "f/c " << c.f << " alpha " << c.alpha_deg;
    EXPECT_NEAR(r.Cm_le, c.cm_le, 5e-3 * std::abs(c.cm_le)) << "f/c " << c.f << " alpha " << c.alpha_deg;
  }
}

TEST(StripA1, FlatPlateLiftMomentAndZeroDrag) {
  for (double a : {2.0, 5.0, 10.0}) {
    const double s = std::sin(a * M_PI / 180.0);
    const Strip2dResult r = solve_strip_2d(arc(20, 0.0), a, LatticeLayout::kQuarterChordShift);
    // Validation A1 flat plate: Cl = 2 pi sin(alpha); the 1/4-3/4 lattice is exact for
    // the flat plate at any n, so only round-off remains.
    EXPECT_NEAR(r.Cl, 2.0 * M_PI * s, 1e-10);
    // Centre of pressure exactly at c/4: Cm_LE = -(pi/4) sin(2 alpha) to round-off.
    EXPECT_NEAR(r.Cm_le, -0.25 * M_PI * std::sin(2.0 * a * M_PI / 180.0), 1e-10);
    EXPECT_NEAR(r.Cd, 0.0, 1e-14) << "2-D potential drag must vanish (round-off only)";
  }
}

// docs/theory.md §3: the unshifted layout samples the slope a quarter panel early, an
// incidence error ~2f/n, so its lift deficit is ~ -4 pi f / n: first order in 1/n.
TEST(StripA1, UnshiftedLayoutHasFirstOrderLiftDeficit) {
  double previous = 0.0;
  for (int n : {20, 40, 80}) {
    const Strip2dResult r = solve_strip_2d(arc(n, 0.1), 5.0, LatticeLayout::kUnshifted);
    const double deficit = r.Cl - 1.79947;
    std::printf("unshifted n %d: Cl %.5f, deficit %.5f (-4 pi f / n = %.5f)\n", n, r.Cl, deficit,
                -4 * M_PI * 0.1 / n);
    // Within 5% of the first-order estimate (its next term is O(1/n^2)).
    EXPECT_NEAR(deficit, -4.0 * M_PI * 0.1 / n, 0.05 * 4.0 * M_PI * 0.1 / n) << "n = " << n;
    // Halves as n doubles (first order): ratio 2 within 5%.
    if (n > 20) {
      EXPECT_NEAR(previous / deficit, 2.0, 0.1) << "n = " << n;
    }
    previous = deficit;
  }
}

// Validation B1: the NACA a = 0.8 mean line at its ideal angle (1.5396 deg per unit
// design Cl) gives its design Cl and the uniform loading 2 c_li / (1 + a) back to 0.8c.
TEST(StripB1, NacaA08AtIdealAngle) {
  const double cli = 1.0, a = 0.8;
  EXPECT_NEAR(test::naca_a_ideal_alpha(a, cli) * 180.0 / M_PI, 1.5396, 1e-4);  // validation B1
  const auto line = test::section_line(40, [&](double x) { return test::naca_a_y(x, a, cli); });
  const Strip2dResult r = solve_strip_2d(line, test::naca_a_ideal_alpha(a, cli) * 180.0 / M_PI,
                                         LatticeLayout::kQuarterChordShift);
  std::printf("B1 a=0.8 at ideal alpha: Cl %.4f (design %.3f)\n", r.Cl, cli);
  // Thin-aerofoil theory is linear; the lattice applies the exact (curved) boundary
  // condition and samples the log-singular slope at x = a: 1% covers both at n = 40.
  EXPECT_NEAR(r.Cl, cli, 0.01 * cli);
  const double plateau = 2.0 * cli / (1.0 + a);
  for (size_t k = 0; k < r.loading_cp.size(); ++k) {
    const double x = r.collocation_x_over_c[k];
    // Flat from the second panel to 0.75c (away from the leading-edge panel and the
    // slope singularity at 0.8c): 3% of the plateau, the discrete lattice's ripple.
    if (x > 0.05 && x < 0.75) {
      EXPECT_NEAR(r.loading_cp[k], plateau, 0.03 * plateau) << "x/c " << x;
    }
  }
}

}  // namespace
}  // namespace telltale::aero
