// SPDX-License-Identifier: GPL-3.0-or-later
// A solver step as the 3-D view draws it: ΔCp per panel on the flying grid, wakes as
// sheets with their ring strengths.
#include <gtest/gtest.h>

#include "tests/viz/fixture_sail.h"
#include "viz/snapshot_scene.h"

namespace telltale::viz {
namespace {

coupling::Snapshot fake_snapshot(int wake_rows) {
  coupling::Snapshot snap;
  coupling::SailState sail;
  sail.name = "main";
  sail.component = aero::ComponentId(0);
  sail.mould_aero = test::fixture_sail();
  sail.flying_aero = sail.mould_aero;
  for (Vec3& p : sail.flying_aero.points_gff_m) p.y() += 0.1;  // "deflected"
  snap.sails.push_back(sail);
  aero::StepResult aero;
  aero::SurfaceSnapshot s;
  s.component = sail.component;
  s.panels_i = 30;
  s.panels_j = 10;
  for (int k = 0; k < 300; ++k) s.delta_cp.push_back(0.01 * k);
  s.cp_windward.assign(300, 0.5);
  s.cp_leeward.assign(300, -1.0);
  aero.surfaces.push_back(s);
  aero::WakeSnapshot w;
  w.component = sail.component;
  w.rows = wake_rows;
  w.points_per_row = 11;
  for (int r = 0; r < wake_rows; ++r)
    for (int j = 0; j < 11; ++j) w.points_gff_m.emplace_back(5.0 + r, 1.0, 1.0 + j);
  w.ring_strength_m2ps.assign(static_cast<size_t>(std::max(0, (wake_rows - 1) * 10)), 2.0);
  aero.wakes.push_back(w);
  snap.aero = aero;
  return snap;
}

TEST(SnapshotScene, DeltaCpOnTheFlyingGrid) {
  const auto snap = fake_snapshot(4);
  const SceneContent scene = scene_from_snapshot(snap);
  ASSERT_EQ(scene.sails.size(), 1U);
  EXPECT_EQ(scene.sails[0].grid.points_gff_m, snap.sails[0].flying_aero.points_gff_m);
  EXPECT_EQ(scene.sails[0].scalar.location, ScalarLocation::kPanel);
  EXPECT_EQ(scene.sails[0].scalar.values, snap.aero->surfaces[0].delta_cp);
  EXPECT_EQ(scene.sails[0].scalar.title, "Delta Cp [-]");
  ASSERT_EQ(scene.wakes.size(), 1U);
  EXPECT_EQ(scene.wakes[0].grid.ni, 11);  // spanwise points
  EXPECT_EQ(scene.wakes[0].grid.nj, 4);   // rows downstream
  EXPECT_EQ(scene.wakes[0].scalar.values.size(), 30U);
  EXPECT_TRUE(validate(scene).ok()) << validate(scene).message();
}

TEST(SnapshotScene, FieldsWakesAndEmptyCases) {
  auto snap = fake_snapshot(1);  // one row: no ring yet, nothing to draw
  EXPECT_TRUE(scene_from_snapshot(snap).wakes.empty());
  SnapshotStyle style;
  style.field = SailField::kCpLeeward;
  style.show_wakes = false;
  snap = fake_snapshot(3);
  const SceneContent lee = scene_from_snapshot(snap, style);
  EXPECT_EQ(lee.sails[0].scalar.values, std::vector<double>(300, -1.0));
  EXPECT_TRUE(lee.wakes.empty());
  // Structure-only step: no aero results, the sail is drawn uncoloured.
  snap.aero.reset();
  const SceneContent bare = scene_from_snapshot(snap);
  EXPECT_TRUE(bare.sails[0].scalar.values.empty());
  // A field that does not match the grid is not drawn (never mis-assigned).
  snap = fake_snapshot(3);
  snap.aero->surfaces[0].delta_cp.pop_back();
  EXPECT_TRUE(scene_from_snapshot(snap).sails[0].scalar.values.empty());
}

TEST(SnapshotScene, StructuralFieldsOnTheDeflectedStructuresGrid) {
  auto snap = fake_snapshot(3);
  // A 4 x 3 membrane: positions and one value per node.
  StructuredGrid g;
  g.ni = 4;
  g.nj = 3;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 4; ++i) g.points_gff_m.emplace_back(i, 0.2, 1.0 + j);
  auto& st = snap.sails[0];
  st.structure.positions = g;
  for (int k = 0; k < 12; ++k) {
    st.node_strain.push_back(1e-3 * k);
    st.node_tension_N.push_back(10.0 * k);
    st.node_deflection_m.push_back(0.01 * k);
  }
  const std::pair<SailField, const std::vector<double>*> cases[] = {
      {SailField::kStrain, &st.node_strain},
      {SailField::kTension, &st.node_tension_N},
      {SailField::kDeflection, &st.node_deflection_m}};
  for (const auto& [field, values] : cases) {
    SnapshotStyle style;
    style.field = field;
    const SceneContent scene = scene_from_snapshot(snap, style);
    EXPECT_EQ(scene.sails[0].grid.points_gff_m, g.points_gff_m) << field_title(field);
    EXPECT_EQ(scene.sails[0].scalar.location, ScalarLocation::kNode);
    EXPECT_EQ(scene.sails[0].scalar.values, *values);
    EXPECT_EQ(scene.sails[0].scalar.title, field_title(field));
    EXPECT_EQ(scene.colour_map, ColourMap::kViridis);
    EXPECT_TRUE(validate(scene).ok()) << validate(scene).message();
  }
  // An aero-only step has no membrane: the flying grid, uncoloured, never a wrong field.
  auto rigid = fake_snapshot(3);
  SnapshotStyle style;
  style.field = SailField::kTension;
  const SceneContent scene = scene_from_snapshot(rigid, style);
  EXPECT_EQ(scene.sails[0].grid.points_gff_m, rigid.sails[0].flying_aero.points_gff_m);
  EXPECT_TRUE(scene.sails[0].scalar.values.empty());
  // Every field has a title with its unit.
  for (SailField f : kAllSailFields) EXPECT_NE(field_title(f).find('['), std::string::npos);
}

}  // namespace
}  // namespace telltale::viz
