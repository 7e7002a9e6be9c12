// SPDX-License-Identifier: GPL-3.0-or-later
// The boundary layer switched on in a run (boundary_layer.enabled, the Runner's aero
// policy lists the viscous stage): on the Test 2 sail made flat and set at zero incidence
// the face speed is the onset speed on every panel (no lift, no wake vorticity), so every
// streamline is a flat plate and the sail's friction drag must be the flat-plate value of
// each spanwise strip: 2 q c dz C_F(Re_c), both faces (docs/validation.md C1, C4).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupling/runner.h"
#include "test_cases.h"

namespace telltale::coupling {
namespace {

using testing::flat_test2;
using testing::strip_sum;

struct Measured {
  double viscous_drag_N, reference_N, induced_drag_N;
};

template <typename CF>
Measured run_flat(Case c, CF cf) {
  Runner r(c);
  r.run();
  const Snapshot snap = r.snapshot();
  EXPECT_TRUE(snap.record.viscous);
  EXPECT_EQ(snap.boundary_layers.size(), 1u);
  const double U = c.wind.apparent_speed_mps, q = 0.5 * c.aero.air_density_kgm3 * U * U;
  return {snap.record.viscous_total.drag_N,
          strip_sum(snap.sails.front().flying_aero, q, U, c.boundary_layer.march.nu_m2s, cf),
          snap.record.total.drag_N - snap.record.viscous_total.drag_N};
}

// Laminar: N_crit 20 keeps the layer laminar below Re_x ~ 1e7 (tests/boundary_layer
// C1), Blasius C_F = 1.32823 / sqrt(Re_c). Acceptance 1 %: the march is within 0.3 % of
// Blasius (C1), the rest for the ten-row midpoint sum of a chord that varies linearly
// across each row (sqrt(c) is smooth: its midpoint-rule error over a row is below 0.1 %)
// and the tracer's lines, which are straight here but sampled at 0.2 cell. Measured +0.005 %.
TEST(ViscousRun, FlatSailLaminarFrictionIsBlasius) {
  Case c = flat_test2();
  c.boundary_layer.march.n_crit = 20.0;
  const Measured m = run_flat(c, [](double re) { return 1.32823 / std::sqrt(re); });
  std::printf("laminar: viscous drag %.4f N, Blasius strips %.4f N (%+.2f %%), induced %.2e N\n",
              m.viscous_drag_N, m.reference_N, 100.0 * (m.viscous_drag_N / m.reference_N - 1.0),
              m.induced_drag_N);
  EXPECT_NEAR(m.viscous_drag_N, m.reference_N, 0.01 * m.reference_N);
}

// Turbulent from the luff (a trip at 0 on both faces): White's C_F = 0.523 / ln^2(0.06 Re).
// Acceptance 3 %, the method's own on a plate (tests/boundary_layer C4, measured -1 % at
// Re 1e6-1e7), the strip sum adding under 0.1 % as above. Measured -1.5 %.
TEST(ViscousRun, FlatSailTrippedFrictionIsWhitesTurbulentPlate) {
  Case c = flat_test2();
  c.boundary_layer.forced_transition_windward = 0.0;
  c.boundary_layer.forced_transition_leeward = 0.0;
  const Measured m = run_flat(c, [](double re) { return 0.523 / std::pow(std::log(0.06 * re), 2); });
  std::printf("turbulent: viscous drag %.4f N, White strips %.4f N (%+.2f %%)\n", m.viscous_drag_N,
              m.reference_N, 100.0 * (m.viscous_drag_N / m.reference_N - 1.0));
  EXPECT_NEAR(m.viscous_drag_N, m.reference_N, 0.03 * m.reference_N);
}

// Requirement: off by default, the viscous stage is not in the run and the record carries
// no viscous part; the loads are the lattice's alone (bit-identical to a run without the
// section: tests/io compares an example's summary with the section absent and off).
TEST(ViscousRun, OffByDefaultTheLoadsAreTheLatticesAlone) {
  Case c = flat_test2();
  c.boundary_layer.enabled = false;
  Runner r(c);
  r.run();
  EXPECT_FALSE(r.snapshot().record.viscous);
  EXPECT_TRUE(r.snapshot().boundary_layers.empty());
}

// On the cambered Test 2 sail at 11.5 deg: the friction adds drag along the wind and
// the thrust falls by its X part; the totals are the lattice's plus the friction.
TEST(ViscousRun, Test2FrictionAddsToTheLatticeLoads) {
  Case c = testing::small_test2(1000, 4);
  c.kind = AnalysisKind::kAero;
  Case off = c;
  c.boundary_layer.enabled = true;
  Runner on_r(c), off_r(off);
  on_r.run();
  off_r.run();
  const StepRecord on = on_r.snapshot().record, inviscid = off_r.snapshot().record;
  ASSERT_TRUE(on.viscous);
  EXPECT_GT(on.viscous_total.drag_N, 0.0);
  // The lattice part is the same run (the layer feeds nothing back to the lattice yet).
  EXPECT_NEAR((on.total.force_gff_N - on.viscous_total.force_gff_N - inviscid.total.force_gff_N).norm(), 0.0,
              1e-9 * inviscid.total.force_gff_N.norm());
  EXPECT_NEAR(on.total.thrust_N, inviscid.total.thrust_N + on.viscous_total.thrust_N,
              1e-9 * std::abs(inviscid.total.thrust_N));
  EXPECT_LT(on.viscous_total.thrust_N, 0.0);
}

// The displacement feedback (boundary_layer.displacement_feedback): on the flat sail at zero
// incidence the two faces' layers are the same, so their blowing cancels in the
// transpiration (the mean surface does not move) and the lift stays zero to round-off; on
// the cambered rigid Test 2 sail the thicker leeward layer aft decambers it: less side
// force than the same run without the feedback, and the viscous-inviscid change per step
// falls (under-relaxed, the coupling settles).
TEST(ViscousRun, DisplacementFeedbackKeepsTheFlatSailAtZeroLiftAndDecambersTest2) {
  Case flat = flat_test2();
  flat.boundary_layer.displacement_feedback = true;
  Runner rf(flat);
  rf.run();
  EXPECT_NEAR(rf.snapshot().record.total.lift_N, 0.0, 1e-6 * rf.snapshot().record.viscous_total.drag_N);

  Case c = testing::small_test2(1000, 12);
  c.kind = AnalysisKind::kAero;
  c.boundary_layer.enabled = true;
  Case fb = c;
  fb.boundary_layer.displacement_feedback = true;
  Runner r0(c), r1(fb);
  const RunSummary s0 = r0.run(), s1 = r1.run();
  EXPECT_LT(s1.history.back().total.side_force_N, s0.history.back().total.side_force_N);
  EXPECT_LT(s1.history.back().displacement_change_mps, 0.5 * s1.history.front().displacement_change_mps);
  std::printf("feedback: side force %.2f N against %.2f N; transpiration change %.4f -> %.4f m/s\n",
              s1.history.back().total.side_force_N, s0.history.back().total.side_force_N,
              s1.history.front().displacement_change_mps, s1.history.back().displacement_change_mps);
}

// The separation model (boundary_layer.separation_model) does nothing where the layer finds
// no separation: on the flat sail at zero incidence no line separates, so no panel is held,
// the outflow stays zero and the loads are bit-identical to the run without the model.
TEST(ViscousRun, SeparationModelChangesNothingOnAnAttachedSail) {
  Case off = flat_test2();
  off.coupling.max_steps = 6;
  Case on = off;
  on.boundary_layer.separation_model = true;
  Runner r0(off), r1(on);
  const RunSummary s0 = r0.run(), s1 = r1.run();
  ASSERT_EQ(s0.history.size(), s1.history.size());
  for (std::size_t k = 0; k < s0.history.size(); ++k) {
    EXPECT_EQ(s0.history[k].total.force_gff_N, s1.history[k].total.force_gff_N) << "step " << k;
    EXPECT_EQ(s0.history[k].total.moment_gff_Nm, s1.history[k].total.moment_gff_Nm) << "step " << k;
    EXPECT_EQ(s1.history[k].displacement_change_mps, 0.0) << "step " << k;
  }
  const Snapshot snap = r1.snapshot();
  for (const auto* f : {&snap.boundary_layers.front().windward, &snap.boundary_layers.front().leeward})
    for (std::size_t p = 0; p < f->held_speed_mps.size(); ++p) {
      EXPECT_EQ(f->held_speed_mps[p], 0.0) << p;
      EXPECT_EQ(f->outflow_mps[p], 0.0) << p;
    }
}

// On the cambered rigid Test 2 sail (11.5 deg, 40 aero steps) the leeward layer separates
// near the leech (docs/validation-a3.md), so some panels are held. There the face speed
// behind the separation point is below its value at the point (the trailing-edge pressure
// recovery), and the model's outflow only lowers a face speed (its update's sensitivity,
// boundary_layer/separation_model.h), so it stays at zero: the model holds the pressure of a
// separated region only where the attached flow would be faster than at separation (a
// leading-edge or bluff separation); a few panels at the head, where the speed behind the
// separation is above its value there, get an outflow up to the cap that does not settle
// (docs/boundary-layer.md). Checked over every step: held panels found, every outflow finite
// and within [0, held]; the side force within 0.1 % of the run without the model (measured
// -0.009 %: the held region is about 2 % of the sail and mostly without outflow).
TEST(ViscousRun, SeparationModelOnTest2HoldsTheLeechRegionWithinBounds) {
  Case c = testing::example_project("test2-trapezoid.json").analysis;  // the paper's 30 x 10 grid
  c.coupling.max_steps = 40;
  c.kind = AnalysisKind::kAero;
  c.boundary_layer.enabled = true;
  Case m = c;
  m.boundary_layer.separation_model = true;
  Runner r0(c), r1(m);
  int held = 0;  // held panel-steps over the run
  double max_outflow = 0.0;
  const RunSummary s0 = r0.run();
  const RunSummary s1 = r1.run([&](const StepRecord&, const Runner& r) {
    const Snapshot snap = r.snapshot();
    for (const auto* f : {&snap.boundary_layers.front().windward, &snap.boundary_layers.front().leeward})
      for (std::size_t p = 0; p < f->held_speed_mps.size(); ++p) {
        if (f->held_speed_mps[p] > 0.0) ++held;
        EXPECT_TRUE(std::isfinite(f->outflow_mps[p]));
        EXPECT_GE(f->outflow_mps[p], 0.0);
        if (f->held_speed_mps[p] > 0.0) {
          EXPECT_LE(f->outflow_mps[p], f->held_speed_mps[p]);
        }
        max_outflow = std::max(max_outflow, f->outflow_mps[p]);
      }
    return CallbackResult::kContinue;
  });
  for (const StepRecord& rec : s1.history) ASSERT_TRUE(rec.total.force_gff_N.allFinite());
  std::printf(
      "Test 2 with the separation model: %d held panel-steps, largest outflow %.3f m/s, "
      "side force %.2f N (without %.2f N), thrust %.2f N (without %.2f N), last change %.2e m/s\n",
      held, max_outflow, s1.history.back().total.side_force_N, s0.history.back().total.side_force_N,
      s1.history.back().total.thrust_N, s0.history.back().total.thrust_N,
      s1.history.back().displacement_change_mps);
  EXPECT_GT(held, 0);
  EXPECT_NEAR(s1.history.back().total.side_force_N, s0.history.back().total.side_force_N,
              1e-3 * s0.history.back().total.side_force_N);
}

// boundary_layer.remarch_tolerance: a line is kept while the face speeds of its panels move
// by at most tol of its largest speed. A kept layer's wall shear is that of an edge
// velocity off by at most that fraction, and the shear goes as ue^1.5 (laminar) to ue^1.8
// (turbulent), so the viscous drag may be off by about 2 tol from that alone; a transition
// or separation point held back by one station adds to it. Acceptance for tol 0.005 on the
// coarse rigid Test 2 sail over 30 steps: the viscous drag within 2 % (four times the shear
// bound, for the held-back transition points), the total side force within 1e-3
// relative (the friction is 0.1 % of it); the tolerance 0 run marches every line.
TEST(ViscousRun, RemarchToleranceKeepsLinesAndTheResultWithinItsBound) {
  Case c = testing::small_test2(1000, 30);
  c.kind = AnalysisKind::kAero;
  c.boundary_layer.enabled = true;
  Case k = c;
  k.boundary_layer.remarch_tolerance = 0.005;
  Runner r0(c), r1(k);
  const RunSummary s0 = r0.run(), s1 = r1.run();
  const StepRecord &a = s0.history.back(), &b = s1.history.back();
  const int kept = r1.snapshot().boundary_layers.front().kept_lines;
  const int lines = static_cast<int>(r1.snapshot().boundary_layers.front().lines.size());
  EXPECT_EQ(r0.snapshot().boundary_layers.front().kept_lines, 0);
  std::printf(
      "remarch tolerance 0.005: %d of %d lines kept at the last step; viscous drag %.4f N against "
      "%.4f N (%+.3f %%), side force %.3f N against %.3f N\n",
      kept, lines, b.viscous_total.drag_N, a.viscous_total.drag_N,
      100.0 * (b.viscous_total.drag_N / a.viscous_total.drag_N - 1.0), b.total.side_force_N,
      a.total.side_force_N);
  EXPECT_GT(kept, 0);
  EXPECT_NEAR(b.viscous_total.drag_N, a.viscous_total.drag_N, 0.02 * a.viscous_total.drag_N);
  EXPECT_NEAR(b.total.side_force_N, a.total.side_force_N, 1e-3 * std::abs(a.total.side_force_N));
}

// The example with the layer on (resources/examples/default-sloop-viscous.json): two sails,
// the genoa's attachment line behind its luff on some rows. A few aero steps: every
// station of every line finite, each sail's friction drag positive, the marches reported.
TEST(ViscousRun, TheViscousSloopExampleGivesFiniteLayersOnBothSails) {
  Case c = testing::example_project("default-sloop-viscous.json").analysis;
  ASSERT_TRUE(c.boundary_layer.enabled);
  c.kind = AnalysisKind::kAero;
  c.coupling.max_steps = 4;
  Runner r(c);
  r.run();
  const Snapshot snap = r.snapshot();
  ASSERT_EQ(snap.boundary_layers.size(), 2u);
  ASSERT_EQ(snap.record.viscous_sails.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_GT(snap.record.viscous_sails[k].drag_N, 0.0) << k;
    for (const auto& l : snap.boundary_layers[k].lines) {
      ASSERT_GE(l.layer.stations.size(), 2u);
      for (const auto& st : l.layer.stations)
        ASSERT_TRUE(std::isfinite(st.theta_m) && std::isfinite(st.cf) && std::isfinite(st.h) &&
                    st.theta_m >= 0.0)
            << "sail " << k << " row " << l.row;
    }
  }
}

}  // namespace
}  // namespace telltale::coupling
