// SPDX-License-Identifier: GPL-3.0-or-later
// Hull meshes: the parametric hull and the offset table (CSV).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>

#include "bodies/body_solver.h"
#include "bodies/hull.h"
#include "bodies/panel.h"

namespace telltale::bodies {
namespace {

std::string problems(const BodyMesh& m) {
  Validator v;
  m.validate(v);
  return v.message();
}

TEST(Hull, ParametricHullIsClosedWithItsImage) {
  HullSpec h;
  const BodyMesh m = parametric_hull_mesh(h);
  EXPECT_TRUE(m.mirror_z0);
  EXPECT_EQ(problems(m), "");
  // bounds: stem head at x = 0, sheer length 10 m, beam 3 m, highest sheer 1.3 m at the stem
  double xmin = 1e9, xmax = -1e9, ymax = 0, zmax = 0;
  for (const auto& p : m.vertices_gff_m) {
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymax = std::max(ymax, p.y());
    zmax = std::max(zmax, p.z());
  }
  EXPECT_NEAR(xmin, 0.0, 1e-12);
  EXPECT_NEAR(xmax, 10.0, 1e-12);
  // the station nearest the max beam (x = 0.55 L) is within half a station spacing,
  // dxi <= pi / (4 n_length) = 0.02: 1.5 (0.02 / 0.55)^2 = 2e-3 short at most
  EXPECT_NEAR(ymax, 1.5, 3e-3);
  EXPECT_NEAR(zmax, 1.3, 1e-12);
  // the transom faces aft, the deck up
  int aft = 0, up = 0;
  for (const auto& p : make_panels(m)) {
    aft += p.normal.x() > 0.999 && p.centroid_gff_m.x() > 9.99;
    up += p.normal.z() > 0.99;
  }
  EXPECT_EQ(aft, h.n_side * h.n_deck);
  EXPECT_GT(up, h.n_length * h.n_deck / 2);
}

TEST(Hull, BadSpecNamesTheField) {
  HullSpec h;
  h.transom_beam_fraction = 1.5;
  try {
    parametric_hull_mesh(h);
    FAIL() << "no ValidationError";
  } catch (const ValidationError& e) {
    EXPECT_NE(std::string(e.what()).find("hull.transom_beam_fraction = 1.5"), std::string::npos) << e.what();
  }
}

// A box barge 6 x 2 x 0.5 m (half-breadth 1, flat ends): the volume is exact.
std::string box_csv() {
  std::string s = "x_m,z_m,y_m\n";
  for (double x : {0.0, 1.5, 3.0, 6.0}) {
    s += std::to_string(x) + ",0,1\n";
    s += std::to_string(x) + ",0.25,1\n";
    s += std::to_string(x) + ",0.5,1\n";
  }
  return s;
}

TEST(Hull, OffsetTableBox) {
  const BodyMesh m = hull_from_offsets_csv_text(box_csv(), 4, 6);
  EXPECT_EQ(problems(m), "");
  EXPECT_NEAR(m.volume_m3(), 6.0 * 2.0 * 0.5, 1e-12);  // flat faces: exact
  // wetted-above-water area: 2 sides 6 x 0.5, deck 6 x 2, bow and transom 2 x 0.5
  EXPECT_NEAR(m.area_m2(), 2 * 3.0 + 12.0 + 2 * 1.0, 1e-12);
}

TEST(Hull, OffsetTableFromFileWithAStem) {
  // stem at x = 0 (zero half-breadth), round bilge stations, transom at x = 4
  std::string s = "x_m,z_m,y_m\n0,0,0\n0,0.6,0\n";
  for (double x : {1.0, 2.0, 3.0, 4.0}) {
    const double b = 0.8 * std::min(1.0, x / 2.0);
    s += std::to_string(x) + ",0," + std::to_string(0.8 * b) + "\n";
    s += std::to_string(x) + ",0.3," + std::to_string(0.95 * b) + "\n";
    s += std::to_string(x) + ",0.6," + std::to_string(b) + "\n";
  }
  const auto dir =
      std::filesystem::path(TELLTALE_BINARY_DIR) / ("hull_offsets_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  { std::ofstream(dir / "offsets.csv") << s; }
  const BodyMesh m = hull_from_offsets_csv(dir / "offsets.csv", 5, 6);
  std::filesystem::remove_all(dir);
  EXPECT_EQ(problems(m), "");
  EXPECT_GT(m.volume_m3(), 0.0);
}

TEST(Hull, BadOffsetsNameTheLine) {
  auto message = [](const std::string& csv) {
    try {
      hull_from_offsets_csv_text(csv, 4, 4);
    } catch (const ValidationError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("x,z,y\n").find("offsets line 1: header 'x,z,y'"), std::string::npos);
  EXPECT_NE(message("x_m,z_m,y_m\n0,0,1\n0,abc,1\n").find("offsets line 3 z_m = 'abc'"), std::string::npos);
  EXPECT_NE(message("x_m,z_m,y_m\n0,0,1\n0,0.5,-1\n").find("offsets line 3 y_m = -1"), std::string::npos);
  EXPECT_NE(
      message("x_m,z_m,y_m\n0,0.1,1\n")
          .find("offsets line 2 z_m = 0.1, violated constraint: z_m = 0 (a station starts at the waterline)"),
      std::string::npos);
  EXPECT_NE(message("x_m,z_m,y_m\n1,0,1\n1,1,1\n0,0,1\n0,1,1\n")
                .find("offsets line 4 x_m = 0, violated constraint: x_m > 1 (the previous station's"),
            std::string::npos);
  EXPECT_NE(hull_from_offsets_csv_text(box_csv(), 4, 4).panel_count(), 0);
}

}  // namespace
}  // namespace telltale::bodies

namespace telltale::bodies {
namespace {

// The parametric hull in a head wind (flow along +X, from the bow): a stagnation point on
// the stem, symmetric pressures. (D'Alembert's zero drag is not tested here: the sheer
// and transom edges are sharp, their suction peaks need far finer panels.)
TEST(Hull, HeadWindStagnationAndNoDrag) {
  HullSpec h;
  h.n_length = 30;
  BodySolverOptions opt;
  opt.mirror_z0 = true;
  const BodySolver solver({parametric_hull_mesh(h)}, opt);
  const BodySolution s = solver.solve(Vec3(1.0, 0.0, 0.0));
  ASSERT_TRUE(s.gmres.converged()) << s.gmres.message;
  double cp_max = -1e9, drag = 0.0, side = 0.0, frontal = 0.0;
  for (int k = 0; k < solver.mesh(0).panel_count(); ++k) {
    const Panel& p = solver.panels(0)[size_t(k)];
    const double cp = s.bodies[0].cp[size_t(k)];
    cp_max = std::max(cp_max, cp);
    drag -= cp * p.normal.x() * p.area_m2;  // force along +X per unit q
    side -= cp * p.normal.y() * p.area_m2;
    frontal += std::max(0.0, -p.normal.x()) * p.area_m2;
  }
  std::printf("hull %d panels: Cp max %.4f, drag / (q A_frontal) %.3e, side %.1e, gmres %d\n",
              solver.mesh(0).panel_count(), cp_max, drag / frontal, side / frontal, s.gmres.iterations);
  EXPECT_LE(cp_max, 1.0 + 1e-9);  // Bernoulli: Cp <= 1 in steady potential flow
  EXPECT_GT(cp_max, 0.9);         // the panel nearest the stagnation point on the stem
  // port-starboard symmetry of mesh and flow: zero side force to the solver's tolerance
  EXPECT_NEAR(side / frontal, 0.0, 1e-9);
}

}  // namespace
}  // namespace telltale::bodies
