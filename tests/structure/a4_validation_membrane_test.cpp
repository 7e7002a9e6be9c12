// SPDX-License-Identifier: GPL-3.0-or-later
// Validation A4 (paper "Aero-Structures Validation Case", Figures 14-16): a 1.2 m x 1.5 m
// membrane sealed on all edges, two 1 mil Mylar films with 240 fibres of 1600 denier PEN
// concentrated right of centre, 42 mm of water. The measured data are not public: reproduce
// the set-up and the qualitative results (peak deflection left of centre; grids 12x10 and
// 40x32 give the same shape; converged in under 15 steps).
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.h"
#include "structure/membrane.h"
#include "structure_test_util.h"

namespace telltale::structure {
namespace {

constexpr double kWidth = 1.5;   // validation A4: u (x) across the panel [m]
constexpr double kHeight = 1.2;  // validation A4: v (y) [m]
// validation A4: 42 mm of water = rho g h = 411.9 Pa
const double kPressure = constants::kRhoWater_kgm3 * constants::kGravity_ms2 * 0.042;

// Our material data (the paper gives only the names): Mylar (PET film) E = 4.8 GPa, 1 mil =
// 25.4 um thick; PEN fibre modulus 25 GPa, density 1360 kg/m^3.
MembraneSpec a4_spec(bool biased) {
  MembraneSpec s;
  s.material = BaseMaterial::isotropic_film(4.8e9, 25.4e-6, 2);
  s.poisson_ratio = 0.3;
  s.constraints.fixed_edges = {SailEdge::kLuff, SailEdge::kLeech, SailEdge::kFoot, SailEdge::kHead};
  const double ae = Fibre::strength_from_denier(1600.0, 25.0, 1360.0);
  // 240 fibres across the 1.2 m direction; biased: density rising linearly to the right
  // (u_k = sqrt((k + 1/2) / 240)), else evenly spread.
  for (int k = 0; k < 240; ++k) {
    const double t = (k + 0.5) / 240.0;
    const double u = biased ? std::sqrt(t) : t;
    s.fibres.push_back({{Vec2(u, 0.0), Vec2(u, 1.0)}, {}, ae});
  }
  return s;
}

struct Peak {
  double deflection_m = 0.0;
  double x_m = 0.0;
  int iterations = 0;
  SolveStatus termination = SolveStatus::kMaxIterations;
};

// Peak of |w| over the nodes, refined by a parabola through the peak node and its two
// neighbours along each grid direction (the coarse grid samples the crest only every 12.5 cm).
Peak solve_a4(int nu, int nv, bool biased) {
  const StructuredGrid mould = testing::flat_mould(nu, nv, kWidth, kHeight);
  Membrane m(mould, a4_spec(biased));
  const Result r = m.solve_equilibrium(NodeLoads::uniform(mould, kPressure));
  Peak p;
  p.termination = r.termination;
  p.iterations = r.iterations;
  int bi = 0, bj = 0;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i)
      if (r.positions.at(i, j).z() > r.positions.at(bi, bj).z()) {
        bi = i;
        bj = j;
      }
  auto w = [&](int i, int j) { return r.positions.at(i, j).z(); };
  auto vertex = [](double a, double b, double c, double* off) {  // parabola through -1, 0, 1
    const double den = a - 2 * b + c;
    *off = den != 0.0 ? 0.5 * (a - c) / den : 0.0;
    return b - 0.25 * (a - c) * *off;
  };
  if (bi == 0 || bi == nu || bj == 0 || bj == nv) {  // a sealed edge cannot hold the peak
    p.deflection_m = w(bi, bj);
    p.x_m = bi * kWidth / nu;
    return p;
  }
  double oi = 0.0, oj = 0.0;
  const double wi = vertex(w(bi - 1, bj), w(bi, bj), w(bi + 1, bj), &oi);
  const double wj = vertex(w(bi, bj - 1), w(bi, bj), w(bi, bj + 1), &oj);
  p.deflection_m = wi + wj - w(bi, bj);
  p.x_m = (bi + oi) * kWidth / nu;
  return p;
}

TEST(ValidationA4, FibresRightOfCentreMovePeakLeftAndGridsAgree) {
  const Peak coarse = solve_a4(12, 10, true);
  const Peak fine = solve_a4(40, 32, true);
  ASSERT_EQ(coarse.termination, SolveStatus::kConverged);
  ASSERT_EQ(fine.termination, SolveStatus::kConverged);
  RecordProperty("peak_12x10_mm", std::to_string(1e3 * coarse.deflection_m));
  RecordProperty("peak_40x32_mm", std::to_string(1e3 * fine.deflection_m));
  std::printf("A4 peak: 12x10 %.3f mm at x %.3f m (%d it); 40x32 %.3f mm at x %.3f m (%d it)\n",
              1e3 * coarse.deflection_m, coarse.x_m, coarse.iterations, 1e3 * fine.deflection_m, fine.x_m,
              fine.iterations);
  // validation A4: "peak deflection lies left of centre" (centre x = 0.75 m)
  EXPECT_LT(coarse.x_m, 0.5 * kWidth);
  EXPECT_LT(fine.x_m, 0.5 * kWidth);
  // validation A4: grids 12x10 to 40x32 "give the same shape"; we hold that to 2%
  EXPECT_NEAR(coarse.deflection_m, fine.deflection_m, 0.02 * fine.deflection_m);
  // validation A4: "converged in under 15 steps"
  EXPECT_LT(coarse.iterations, 15);
  EXPECT_LT(fine.iterations, 15);
}

TEST(ValidationA4, EvenFibresKeepThePeakCentred) {
  // Control for the test above: the same membrane with the fibres spread evenly is symmetric,
  // so its peak sits at the centre (to the parabolic refinement, well under a cell).
  const Peak even = solve_a4(12, 10, false);
  ASSERT_EQ(even.termination, SolveStatus::kConverged);
  EXPECT_NEAR(even.x_m, 0.5 * kWidth, 0.01 * kWidth);
}

}  // namespace
}  // namespace telltale::structure
