// SPDX-License-Identifier: GPL-3.0-or-later
// Body meshes: closed, outward, volumes against the exact bodies.
#include <gtest/gtest.h>

#include <cmath>

#include "bodies/panel.h"
#include "bodies/shapes.h"
#include "core/constants.h"

namespace telltale::bodies {
namespace {

using constants::kPi;

bool valid(const BodyMesh& m, std::string* message = nullptr) {
  Validator v;
  m.validate(v);
  if (message) *message = v.message();
  return v.ok();
}

TEST(BodyMesh, SphereIsClosedAndOutward) {
  const BodyMesh m = sphere_mesh(2.0, 16, 32);
  std::string msg;
  EXPECT_TRUE(valid(m, &msg)) << msg;
  // 2 x 32 pole triangles + 14 x 32 quads
  int triangles = 0;
  for (const auto& p : m.panels) triangles += BodyMesh::corner_count(p) == 3;
  EXPECT_EQ(triangles, 64);
  EXPECT_EQ(m.panel_count(), 16 * 32);
  // Inscribed polyhedron: the volume falls short of 4/3 pi r^3 by O(h^2), here about
  // (pi/16)^2 / 3 ~ 1.3% for the polar and azimuthal chords together: 2% is the bound.
  EXPECT_NEAR(m.volume_m3(), 4.0 / 3.0 * kPi * 8.0, 0.02 * 4.0 / 3.0 * kPi * 8.0);
  EXPECT_LT(m.volume_m3(), 4.0 / 3.0 * kPi * 8.0);  // inscribed
  for (const auto& p : make_panels(m))              // every normal points away from the centre
    EXPECT_GT(p.normal.dot(p.centroid_gff_m), 0.9 * p.centroid_gff_m.norm());
}

TEST(BodyMesh, VolumeConvergesAtSecondOrder) {
  const double exact = 4.0 / 3.0 * kPi * 3.0 * 0.5 * 0.5;  // spheroid a = 3, b = 0.5
  const double e1 = exact - spheroid_mesh(3.0, 0.5, 20, 20).volume_m3();
  const double e2 = exact - spheroid_mesh(3.0, 0.5, 40, 40).volume_m3();
  // chordal error of a smooth surface: O(h^2), so halving h divides it by 4 (3.9-4.1
  // allows the next term)
  EXPECT_NEAR(e1 / e2, 4.0, 0.1);
}

TEST(BodyMesh, ReversedMeshIsRejected) {
  BodyMesh m = sphere_mesh(1.0, 8, 8);
  for (auto& p : m.panels) std::swap(p[1], p[BodyMesh::corner_count(p) - 1]);
  std::string msg;
  EXPECT_FALSE(valid(m, &msg));
  EXPECT_NE(msg.find("volume > 0"), std::string::npos) << msg;
}

TEST(BodyMesh, OpenMeshIsRejectedUnlessOnTheMirror) {
  BodyMesh m = sphere_mesh(1.0, 8, 8);
  m.panels.pop_back();
  std::string msg;
  EXPECT_FALSE(valid(m, &msg));
  EXPECT_NE(msg.find("open edges"), std::string::npos) << msg;
  MastSpec s;  // on the water: open along Z = 0, closed by its image
  const BodyMesh mast = mast_mesh(s);
  EXPECT_TRUE(mast.mirror_z0);
  EXPECT_TRUE(valid(mast, &msg)) << msg;
  BodyMesh no_mirror = mast;
  no_mirror.mirror_z0 = false;
  EXPECT_FALSE(valid(no_mirror));
}

TEST(BodyMesh, MastVolumes) {
  MastSpec s;
  s.chord_m = s.thickness_m = 0.2;
  s.height_m = 5.0;
  s.n_around = 64;
  // inscribed 64-gon: area (n/2) r^2 sin(2 pi/n) = 0.9984 pi r^2
  const double polygon = 32.0 * 0.01 * std::sin(2.0 * kPi / 64.0);
  EXPECT_NEAR(mast_mesh(s).volume_m3(), polygon * 5.0, 1e-12);  // prisms: exact
  s.foot_gff_m = Vec3(1.0, 0.0, 0.8);                           // stepped on deck: closed at both ends
  const BodyMesh deck = mast_mesh(s);
  EXPECT_FALSE(deck.mirror_z0);
  EXPECT_TRUE(valid(deck));
  EXPECT_NEAR(deck.volume_m3(), polygon * 5.0, 1e-12);
  s.section = MastSection::kElliptical;
  s.thickness_m = 0.1;
  s.rotation_rad = 0.3;
  EXPECT_NEAR(mast_mesh(s).volume_m3(), polygon / 2.0 * 5.0, 1e-12);  // an affine circle
  s.section = MastSection::kWingMast;
  s.chord_m = 0.4;
  s.thickness_m = 0.12;
  const BodyMesh wing = mast_mesh(s);
  EXPECT_TRUE(valid(wing));
  // NACA 00xx area = 0.6809 t c (the closed-trailing-edge thickness form integrated);
  // 64 cosine-spaced points inscribe it within 0.3%
  EXPECT_NEAR(wing.volume_m3(), 0.6809 * 0.12 * 0.4 * 5.0, 0.003 * 0.6809 * 0.12 * 0.4 * 5.0);
}

TEST(BodyMesh, BadMastSpecNamesTheField) {
  MastSpec s;
  s.height_m = -1.0;
  try {
    mast_mesh(s);
    FAIL() << "no ValidationError";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("mast.height_m = -1 m"), std::string::npos) << e.what();
  }
}

TEST(BodyMesh, NeighboursAcrossTheMirror) {
  MastSpec s;
  s.n_around = 8;
  s.n_height = 3;
  const BodyMesh m = mast_mesh(s);
  const auto nb = edge_neighbours(m);
  int image_edges = 0;
  for (const auto& row : nb)
    for (int j : row) image_edges += j < 0;
  EXPECT_EQ(image_edges, 8);  // one per panel of the bottom row
}

}  // namespace
}  // namespace telltale::bodies
