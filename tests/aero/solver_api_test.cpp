// SPDX-License-Identifier: GPL-3.0-or-later
// The solver's contract: validation messages, termination reasons, geometry updates
// that keep the wake, solver paths that agree, snapshot consistency.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "aero/solver.h"
#include "test_grids.h"

namespace telltale::aero {
namespace {

StructuredGrid small_sail(double theta_deg = 0.0) {
  test::SailShape s;
  s.n_chord = 8;
  s.n_span = 6;
  s.z_foot_m = 0.5;
  s.span_m = 4.0;
  s.theta_deg = theta_deg;
  s.chord_m = [](double v) { return 2.0 - v; };
  s.camber = [](double x) { return test::circular_arc_y(x, 0.08); };
  return make_sail(s);
}

const wind::UniformApparentWind kWind(10.0, 8.0);  // beta 10 deg: 10 deg incidence

// The solver's configuration with the one surface's grid replaced.
Configuration regridded(const UnsteadySolver& s, StructuredGrid grid) {
  Configuration c = s.configuration();
  c.set_grid(c.components()[0].id, std::move(grid));
  return c;
}

std::string validation_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "";
}

TEST(AeroApi, OptionsNameFieldValueAndLimit) {
  Options o;
  o.wake_row_chords = 0.0;
  o.max_wake_rows = -1;  // 0 is "tied to the force tolerance"
  const std::string m = o.validate().message();
  // The option table gives every limit its unit.
  EXPECT_NE(
      m.find("aero.wake_row_chords = 0 chords, violated constraint: 0.01 chords <= aero.wake_row_chords "
             "<= 5 chords"),
      std::string::npos)
      << m;
  EXPECT_NE(m.find("aero.max_wake_rows = -1"), std::string::npos) << m;
  EXPECT_TRUE(Options{}.validate().ok()) << Options{}.validate().message();
  EXPECT_NE(validation_message([&] {
              UnsteadySolver(test::surfaces({{"s", small_sail()}}), kWind, o);
            }).find("wake_row_chords"),
            std::string::npos);
}

TEST(AeroApi, BadGridsAndPanelValuesAreRejectedWithTheirField) {
  StructuredGrid thin(1, 5);
  EXPECT_NE(validation_message([&] {
              UnsteadySolver(test::surfaces({{"jib", thin}}), kWind, Options{});
            }).find("(jib).grid: ni = 1"),
            std::string::npos);
  StructuredGrid bad = small_sail();
  bad.at(3, 2).x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(validation_message([&] {
              UnsteadySolver(test::surfaces({{"main", bad}}), kWind, Options{});
            }).find("is not finite"),
            std::string::npos);
  UnsteadySolver s(test::surfaces({{"main", small_sail()}}), kWind, Options{});
  EXPECT_NE(
      validation_message([&] {
        s.set_geometry(regridded(s, StructuredGrid(5, 5)));
      }).find("aero.set_geometry: aero.components[0] (main): ni x nj = 5 x 5, violated constraint: == 9 x 7"),
      std::string::npos);
  EXPECT_NE(validation_message([&] {
              s.set_geometry(test::surfaces({{"main", small_sail()}, {"jib", small_sail()}}));
            }).find("components = 2, violated constraint: == component count 1"),
            std::string::npos);
  const ComponentId main = s.configuration().components()[0].id;
  EXPECT_NE(validation_message([&] {
              s.set_transpiration(main, std::vector<double>(3, 0.0));
            }).find("== panel count 48"),
            std::string::npos);
  EXPECT_NE(
      validation_message([&] {
        s.set_source_strength(ComponentId(2), {});
      }).find("aero.set_source_strength: component id = 2, violated constraint: 0 <= id < component count 1"),
      std::string::npos);
  Configuration c = s.configuration();
  EXPECT_NE(
      validation_message([&] { c.set_grid(ComponentId(), small_sail()); }).find("aero.component id = -1"),
      std::string::npos);
}

TEST(AeroApi, TerminationReasons) {
  Options o;
  o.force_tolerance = 1e-3;
  {
    UnsteadySolver s(test::surfaces({{"main", small_sail()}}), kWind, o);
    double last_change = 1.0;
    const RunSummary r = s.run(40, [&](const StepResult& x) {
      last_change = x.relative_force_change;
      return CallbackResult::kContinue;
    });
    EXPECT_EQ(r.termination, Termination::kConverged) << r.message;
    EXPECT_LT(last_change, 1e-3);
    EXPECT_EQ(r.converged_step, r.steps);  // the run ends at the step that met the criteria
  }
  {
    UnsteadySolver s(test::surfaces({{"main", small_sail()}}), kWind, o);
    CancellationToken token;
    token.request_cancel();
    const RunSummary r = s.run(40, {}, token);
    EXPECT_EQ(r.termination, Termination::kCancelled);
    EXPECT_EQ(r.steps, 0);
  }
  {
    UnsteadySolver s(test::surfaces({{"main", small_sail()}}), kWind, o);
    const RunSummary r = s.run(40, [](const StepResult& x) {
      return x.step == 3 ? CallbackResult::kAbort : CallbackResult::kContinue;
    });
    EXPECT_EQ(r.termination, Termination::kAborted);
    EXPECT_EQ(r.steps, 3);
  }
  {
    Options d = o;
    d.reference_speed_mps = 0.1;  // wake moves at ~8 m/s = 80 V_R > divergence limit 50 V_R
    UnsteadySolver s(test::surfaces({{"main", small_sail()}}), kWind, d);
    const RunSummary r = s.run(40);
    EXPECT_EQ(r.termination, Termination::kDiverged);
    EXPECT_EQ(r.divergence.quantity, DivergedQuantity::kWakeSpeed);
    EXPECT_EQ(to_string(r.divergence.quantity), "wake_speed_mps");
    EXPECT_EQ(r.divergence.step, 1);
    EXPECT_NE(r.message.find("wake convection speed"), std::string::npos) << r.message;
  }
}

class NanWind final : public wind::OnsetFlow {
 public:
  Vec3 apparent_velocity_gff_mps(double) const override {
    return Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  }
};

TEST(AeroApi, NonFiniteOnsetIsReportedNotPropagated) {
  NanWind nan;
  EXPECT_NE(validation_message([&] {
              UnsteadySolver(test::surfaces({{"main", small_sail()}}), nan, Options{});
            }).find("reference speed"),
            std::string::npos);
  Options o;
  o.reference_speed_mps = 10.0;
  UnsteadySolver s(test::surfaces({{"main", small_sail()}}), nan, o);
  const RunSummary r = s.run(60);
  EXPECT_EQ(r.termination, Termination::kDiverged);
  EXPECT_EQ(r.divergence.quantity, DivergedQuantity::kRingStrength);
  EXPECT_EQ(r.divergence.step, 1);  // the first solve meets the NaN onset
}

TEST(AeroApi, SetGeometryKeepsTheWakeAndGmresMatchesLu) {
  Options direct, gmres;
  direct.linear_solver = LinearSolverPolicy::kDirectOnly;
  gmres.linear_solver = LinearSolverPolicy::kGmresOnly;
  UnsteadySolver a(test::surfaces({{"main", small_sail()}}), kWind, direct),
      b(test::surfaces({{"main", small_sail()}}), kWind, gmres);
  for (int k = 0; k < 8; ++k) {
    a.step();
    b.step();
  }
  const StepResult before = a.step();  // step 9
  const int rows_before = before.wakes[0].rows;
  b.step();
  a.set_geometry(regridded(a, small_sail(1.0)));  // sheeted out by 1 deg
  b.set_geometry(regridded(b, small_sail(1.0)));
  const StepResult ra = a.step(), rb = b.step();
  EXPECT_EQ(ra.wakes[0].rows, rows_before + 1) << "the wake must be kept, one row shed";
  EXPECT_TRUE(ra.matrix_refactorised);
  EXPECT_FALSE(rb.matrix_refactorised);
  EXPECT_GT(rb.linear_iterations, 0);
  // GMRES tolerance 1e-10 on the residual: the forces agree to ~1e-9 relative.
  EXPECT_NEAR(rb.total.CL, ra.total.CL, 1e-8 * std::abs(ra.total.CL));
  // 1 deg less incidence, less lift: the new geometry was used (CL_alpha ~ 3/rad: -0.05).
  EXPECT_LT(ra.total.CL, before.total.CL - 0.02);
}

TEST(AeroApi, ThreadsGiveTheSameAnswer) {
  Options one, two;
  one.threads = 1;
  two.threads = 2;
  UnsteadySolver a(test::surfaces({{"main", small_sail()}}), kWind, one),
      b(test::surfaces({{"main", small_sail()}}), kWind, two);
  StepResult ra, rb;
  for (int k = 0; k < 6; ++k) {
    ra = a.step();
    rb = b.step();
  }
  // Identical arithmetic per point; only the LU's blocking may differ: round-off.
  EXPECT_NEAR(ra.total.CL, rb.total.CL, 1e-12);
}

TEST(AeroApi, SnapshotIsConsistent) {
  UnsteadySolver s(test::surfaces({{"main", small_sail()}}), kWind, Options{});
  StepResult r;
  for (int k = 0; k < 10; ++k) r = s.step();
  ASSERT_EQ(r.surfaces.size(), 1U);
  const SurfaceSnapshot& p = r.surfaces[0];
  Vec3 sum = Vec3::Zero();
  for (const Vec3& f : p.panel_force_gff_N) sum += f;
  EXPECT_LT((sum - r.total.force_gff_N).norm(), 1e-9 * r.total.force_gff_N.norm());
  EXPECT_NEAR(r.total.thrust_N, -r.total.force_gff_N.x(), 1e-12);
  EXPECT_NEAR(r.total.side_force_N, r.total.force_gff_N.y(), 1e-12);
  EXPECT_GT(r.total.CL, 0.5);  // 10 deg on a cambered sail: clearly lifting, to leeward (+Y)
  int suction_leeward = 0;
  for (size_t k = 0; k < p.delta_cp.size(); ++k) {
    EXPECT_NEAR(p.delta_cp[k], p.cp_leeward[k] - p.cp_windward[k], 1e-12);
    const Vec3 jump = p.windward_velocity_gff_mps[k] - p.leeward_velocity_gff_mps[k];
    EXPECT_NEAR(jump.dot(p.normal_gff[k]), 0.0, 1e-9) << "the jump is tangential";
    if (p.delta_cp[k] < 0.0) ++suction_leeward;
  }
  EXPECT_EQ(suction_leeward, static_cast<int>(p.delta_cp.size())) << "every panel loads to leeward here";
  // Neumann condition: the mean velocity is tangential at the collocation points.
  for (size_t k = 0; k < p.delta_cp.size(); ++k)
    EXPECT_NEAR(p.mean_velocity_gff_mps[k].dot(p.normal_gff[k]), 0.0, 1e-9 * 8.0);
  // Centre of effort on the sail's span, within the chord.
  EXPECT_GT(r.total.centre_of_effort_gff_m.z(), 0.5);
  EXPECT_LT(r.total.centre_of_effort_gff_m.z(), 4.5);
  EXPECT_EQ(r.wakes[0].rows, 12);  // shed line + near row + 10 convected rows
}

// Two surfaces: every result carries its component id, and is found by it whatever the order.
TEST(AeroApi, ResultsAreMatchedByComponentId) {
  StructuredGrid jib_grid = small_sail(-5.0);           // 5 deg sheeted in: 15 deg incidence
  for (Vec3& p : jib_grid.points_gff_m) p.y() -= 40.0;  // 10 spans to port: little interaction
  Configuration rig;
  const ComponentId jib = rig.add_lifting_surface("jib", jib_grid);
  const ComponentId main = rig.add_lifting_surface("main", small_sail());
  EXPECT_NE(jib, main);
  EXPECT_EQ(rig.component(main).name, "main");
  UnsteadySolver s(rig, kWind, Options{});
  StepResult r;
  for (int k = 0; k < 3; ++k) r = s.step();
  ASSERT_NE(r.surface(jib), nullptr);
  ASSERT_NE(r.surface(main), nullptr);
  EXPECT_EQ(r.surface(jib)->component, jib);
  EXPECT_EQ(r.surface(main)->component, main);
  EXPECT_EQ(r.surface(ComponentId(7)), nullptr);
  ASSERT_NE(r.wake(jib, ShedEdge::kTrailingEdge), nullptr);
  EXPECT_EQ(r.wake(main)->component, main);
  EXPECT_EQ(r.wake(main)->points_per_row, 7);  // the 7 spanwise points of the trailing edge
  // Per-surface forces add up to the total (the same step, the same reference quantities).
  const Vec3 sum = r.surface(jib)->loads.force_gff_N + r.surface(main)->loads.force_gff_N;
  EXPECT_LT((sum - r.total.force_gff_N).norm(), 1e-12 * r.total.force_gff_N.norm());
  // The jib (15 deg incidence, the main 10 deg) lifts more: the two are not swapped.
  EXPECT_GT(r.surface(jib)->loads.CL, r.surface(main)->loads.CL);
}

}  // namespace
}  // namespace telltale::aero
