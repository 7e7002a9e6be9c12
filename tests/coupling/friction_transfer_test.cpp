// SPDX-License-Identifier: GPL-3.0-or-later
// The wall shear to the structures grid (SailModel::load_from_aero with the layer's panel
// friction, docs/boundary-layer.md "Wall shear on the structure"): on the flat Test 2 sail
// at zero incidence the load is pure shear, the nodes carry the layer's friction force to
// round-off (the transfer is conservative by construction), and that force is the
// flat-plate value 2 q c dz C_F(Re_c) of every strip (docs/validation.md C1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "coupling/detail/stage.h"
#include "test_cases.h"

namespace telltale::coupling {
namespace {

struct Loaded {
  RunState run;
  StepRecord record;
  std::optional<aero::StepResult> aero;
};

// The aero and viscous stages for the case's steps, then the loads moved to the nodes.
void load(Loaded& s, const Case& c) {
  s.run.c = c;
  s.run.build_sails();
  const auto aero_stage = make_aero_stage(s.run);
  const auto viscous = make_viscous_stage(c.boundary_layer);
  StepContext ctx{s.run, s.record, s.aero};
  for (int k = 0; k < c.coupling.max_steps; ++k) {
    aero_stage->step(ctx);
    viscous->step(ctx);
  }
  SailModel& sail = s.run.sails.front();
  sail.load_from_aero(surface_of(*s.aero, sail), ctx.q_Pa, &s.run.layers.front().panel_friction_gff_N);
}

// Laminar (N_crit 20), Blasius C_F = 1.32823 / sqrt(Re_c).
TEST(FrictionTransfer, FlatSailAtZeroIncidenceIsPureShearWithThePlatesTotal) {
  Case c = testing::flat_test2();
  c.boundary_layer.march.n_crit = 20.0;
  Loaded s;
  load(s, c);
  const SailModel& sail = s.run.sails.front();
  const Vec3 F = s.run.layers.front().friction_force_gff_N;
  const StructuredGrid& now = sail.membrane().current();
  const std::vector<double> area = structure::node_area_m2(now, now.points_gff_m);
  const auto& traction = sail.loads().friction_traction_gff_Pa;
  ASSERT_EQ(traction.size(), now.points_gff_m.size());
  Vec3 nodes_N = Vec3::Zero(), loaded_N = Vec3::Zero();
  double normal_N = 0.0, pressure_N = 0.0;
  const Vec3 plate_n = (now.at(1, 0) - now.at(0, 0)).cross(now.at(0, 1) - now.at(0, 0)).normalized();
  for (std::size_t k = 0; k < traction.size(); ++k) {
    nodes_N += sail.node_friction_gff_N()[k];
    loaded_N += area[k] * traction[k];  // what the membrane's assembly applies (add_pressure)
    normal_N += std::abs(area[k] * traction[k].dot(plate_n));
    pressure_N += std::abs(sail.loads().pressure_Pa[k]) * area[k];
  }
  const double U = c.wind.apparent_speed_mps, q = 0.5 * c.aero.air_density_kgm3 * U * U;
  const double blasius_N = testing::strip_sum(sail.flying_aero(), q, U, c.boundary_layer.march.nu_m2s,
                                              [](double re) { return 1.32823 / std::sqrt(re); });
  std::printf(
      "friction %.6f N, nodes %.3e N off, loaded %.3e N off, Blasius strips %.6f N (%+.3f %%), "
      "normal %.2e N, |pressure| %.2e N\n",
      F.norm(), (nodes_N - F).norm(), (loaded_N - F).norm(), blasius_N, 100.0 * (F.norm() / blasius_N - 1.0),
      normal_N, pressure_N);
  // Conservative by construction: each panel's force is split with weights that sum to one
  // (or goes whole to one node), and the traction is that force over the very area the
  // membrane multiplies it by; only round-off remains: some 300 panels and 60 nodes of
  // additions at 1.1e-16 each, 1e-12 relative allows 30x that.
  EXPECT_LT((nodes_N - F).norm(), 1e-12 * F.norm());
  EXPECT_LT((loaded_N - F).norm(), 1e-12 * F.norm());
  // Pure shear: the panel friction lies along each face's flow, in the plate (round-off off
  // it), and a flat plate at zero incidence has no lift (the lattice's ΔCp is round-off).
  EXPECT_LT(normal_N, 1e-9 * F.norm());
  EXPECT_LT(pressure_N, 1e-6 * F.norm());
  // All of it drag (the plate lies along the wind): the force is the record's viscous drag.
  EXPECT_NEAR(s.record.viscous_total.drag_N, F.norm(), 1e-6 * F.norm());
  // The total against Blasius: 1 %, as tests/coupling/viscous_run_test.cpp argues (the
  // march within 0.3 % of Blasius, the midpoint strip sum and the tracer the rest).
  EXPECT_NEAR(F.norm(), blasius_N, 0.01 * blasius_N);
}

// Without the layer's friction (an inviscid run) the nodes get no friction traction.
TEST(FrictionTransfer, WithoutTheLayerThereIsNoFrictionTraction) {
  Case c = testing::flat_test2();
  Loaded s;
  load(s, c);
  SailModel& sail = s.run.sails.front();
  sail.load_from_aero(surface_of(*s.aero, sail), 1.0);
  EXPECT_TRUE(sail.loads().friction_traction_gff_Pa.empty());
  EXPECT_TRUE(sail.node_friction_gff_N().empty());
}

// Requirement: a friction list that does not match the panels is refused, naming both sizes.
TEST(FrictionTransfer, AWrongSizeIsRefusedWithBothSizes) {
  Case c = testing::flat_test2();
  c.coupling.max_steps = 1;
  Loaded s;
  load(s, c);
  SailModel& sail = s.run.sails.front();
  const std::vector<Vec3> wrong(3, Vec3::Zero());
  try {
    sail.load_from_aero(surface_of(*s.aero, sail), 1.0, &wrong);
    FAIL() << "a wrong size was accepted";
  } catch (const CouplingError& e) {
    EXPECT_NE(std::string(e.what()).find("3 panel friction forces for"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace telltale::coupling
