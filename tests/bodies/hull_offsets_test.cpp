// SPDX-License-Identifier: GPL-3.0-or-later
// A hull from an offset table (docs/bodies.md "Meshes", docs/project-format.md `hull`):
// the table of the parametric hull's own sections gives the parametric hull; a table of
// every other section is within its stations' interpolation error of it; bad tables name
// the file, the line, the field, the value and the limit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include <Eigen/Geometry>

#include "bodies/base_flow.h"
#include "bodies/body_solver.h"
#include "bodies/hull.h"
#include "bodies/panel.h"
#include "tests/common/scratch.h"

namespace telltale::bodies {
namespace {

// The parametric hull without rake: a table lists stations in planes x = const, and with
// stem_rake_m and transom_rake_m at 0 every parametric station is such a plane (hull.cpp).
HullSpec unraked() {
  HullSpec h;
  h.stem_rake_m = 0.0;
  h.transom_rake_m = 0.0;
  h.stem_head_gff_m = Vec3(-5.6, 0.4, 0.0);
  h.n_length = 20;
  return h;
}

// The largest distance of a station's points from the straight line through its ends.
double off_line(const Station& s) {
  const Vec3 a = s.front(), d = (s.back() - s.front()).normalized();
  double e = 0.0;
  for (const Vec3& p : s) e = std::max(e, ((p - a) - (p - a).dot(d) * d).norm());
  return e;
}

// The table of `stations` (x_m from x0), each station written as `points` points spaced
// unevenly (z/sheer = (m / (points - 1))^1.5) along the straight line from its waterline
// point to its sheer point: a designer's waterlines are not the mesh's, and the reader
// resamples each station to n_side equal lengths along it. 17 significant digits: every
// double is read back exactly.
std::string table(const std::vector<Station>& stations, double x0, int points) {
  std::string s = "x_m,z_m,y_m\n";
  char row[128];
  for (const Station& st : stations)
    for (int m = 0; m < points; ++m) {
      const double t = std::pow(double(m) / (points - 1), 1.5);
      const Vec3 p = m + 1 == points ? st.back() : st.front() + t * (st.back() - st.front());
      std::snprintf(row, sizeof row, "%.17g,%.17g,%.17g\n", p.x() - x0, m == 0 ? 0.0 : p.z(), p.y());
      s += row;
    }
  return s;
}

std::string read(const std::filesystem::path& p) {
  std::stringstream ss;
  ss << std::ifstream(p).rdbuf();
  return ss.str();
}

std::vector<double> cp_in(const BodyMesh& m, const Vec3& onset) {
  BodySolverOptions o;
  o.mirror_z0 = true;
  const BodySolver solver({m}, o);
  const BodySolution s = solver.solve(onset);
  EXPECT_TRUE(s.gmres.converged()) << s.gmres.message;
  return s.bodies[0].cp;
}

// The table of the parametric hull's own 21 sections, written to a file in the test's own
// folder and read back (file and project paths), is the parametric hull: the same panels,
// the vertices to the table's round-off, the same volume, wetted area and Cp in a yawed
// uniform flow, and the same transom for the base flow.
TEST(HullOffsets, TheTableOfTheParametricSectionsIsTheParametricHull) {
  const HullSpec h = unraked();
  const std::vector<Station> st = parametric_hull_stations(h);
  for (const Station& s : st) {
    ASSERT_LT(off_line(s), 1e-12);  // straight stations: the uneven points lie on them
    for (const Vec3& p : s) ASSERT_EQ(p.x(), s.front().x());
  }
  const std::filesystem::path dir = tests::scratch_dir("lines");
  { std::ofstream(dir / "lines.csv") << table(st, h.stem_head_gff_m.x(), 9); }
  HullSpec t = h;
  t.offsets_csv = "lines.csv";
  t.offsets_csv_text = read(dir / "lines.csv");
  Validator v;
  t.validate(v);
  ASSERT_TRUE(v.ok()) << v.message();
  const BodyMesh a = parametric_hull_mesh(h), b = hull_mesh(t);
  const BodyMesh f = hull_from_offsets_csv(dir / "lines.csv", h.n_side, h.n_deck);
  ASSERT_EQ(a.panel_count(), b.panel_count());
  ASSERT_EQ(a.panels, b.panels);
  ASSERT_EQ(a.vertices_gff_m.size(), b.vertices_gff_m.size());
  ASSERT_EQ(f.vertices_gff_m.size(), b.vertices_gff_m.size());
  // The table's x_m = x - x0 and the mesh's x_m + x0 round twice at |x| <= 10 m (2e-15 m);
  // the resampling's lengths along a station of 1.3 m and the straight line's
  // interpolation round a few times more: 1e-12 m bounds them all.
  double dv = 0.0, df = 0.0;
  for (size_t k = 0; k < a.vertices_gff_m.size(); ++k) {
    dv = std::max(dv, (a.vertices_gff_m[k] - b.vertices_gff_m[k]).norm());
    const Vec3 moved = f.vertices_gff_m[k] + Vec3(h.stem_head_gff_m.x(), h.stem_head_gff_m.y(), 0.0);
    df = std::max(df, (a.vertices_gff_m[k] - moved).norm());
  }
  EXPECT_LT(dv, 1e-12);
  EXPECT_LT(df, 1e-12);
  // Volume and area: sums of products of vertex coordinates (about 10 m): 1e-12 m moves
  // them by about 1e-12 x (area 40 m^2 / 1 m) relative: 1e-10 bounds both.
  EXPECT_NEAR(b.volume_m3() / a.volume_m3(), 1.0, 1e-10);
  EXPECT_NEAR(b.area_m2() / a.area_m2(), 1.0, 1e-10);
  // Cp in a uniform flow 20 deg off the bow: GMRES stops at |r| / |b| <= 1e-10, so each mu
  // is within cond x 1e-10 of the exact one (a second-kind equation: cond below 1e2), and
  // Cp = 1 - V^2 takes the surface gradient (mu over a panel of about L / 40): about
  // 2 x 2 x 40 x 1e2 x 1e-10 = 1.6e-6; the vertices' 1e-12 m adds nothing at that level.
  const double yaw = 20.0 * M_PI / 180.0;
  const Vec3 onset(std::cos(yaw), std::sin(yaw), 0.0);
  const std::vector<double> ca = cp_in(a, onset), cb = cp_in(b, onset);
  double dcp = 0.0, cp_min = 0.0;
  for (size_t k = 0; k < ca.size(); ++k) {
    dcp = std::max(dcp, std::abs(ca[k] - cb[k]));
    cp_min = std::min(cp_min, ca[k]);
  }
  std::printf(
      "offsets = parametric: %d panels, vertices %.1e m, volume %.6f m^3, area %.6f m^2, Cp %.1e "
      "(Cp min %.2f)\n",
      a.panel_count(), dv, b.volume_m3(), b.area_m2(), dcp, cp_min);
  EXPECT_LT(dcp, 2e-6);
  // The base flow's transom (normals within 25 deg of +X): the same n_side x n_deck panels.
  const std::vector<int> ta = transom_panels(make_panels(a)), tb = transom_panels(make_panels(b));
  EXPECT_EQ(int(ta.size()), h.n_side * h.n_deck);
  EXPECT_EQ(ta, tb);
}

// A table of every other section (the designer's coarser stations) against the parametric
// hull on all of them. Dropping station j replaces its points P_jk by the straight line
// between stations j - 1 and j + 1 at x_j, a move of at most d_j = max_k |P_jk - P_lin,k|
// (the stations' interpolation error), which bounds the change to first order:
// - volume: the surface moves by d_j times the hat function of the station's panels, so
//   |dV| <= sum over those panels of d_j x area x (moved corners / corners);
// - wetted area: |(x2 - x0) x (x3 - x1)| / 2 changes by at most |x3 - x1| / 2 per unit move
//   of x0 or x2 (a triangle's by half the opposite edge), so
//   |dS| <= sum over those panels and moved corners of d_j x that half length.
// (The coarse panels are flat where the fine pair with moved points folds: second order,
// d^2.) Cp is not compared: the meshes differ, so the panel method's own discretisation
// error, not the stations', sets that difference.
TEST(HullOffsets, ATableOfEveryOtherSectionIsWithinItsInterpolationError) {
  HullSpec h = unraked();
  h.n_length = 40;
  const std::vector<Station> fine = parametric_hull_stations(h);
  std::vector<Station> every_other;
  std::map<double, double> moved;  // x of a dropped station -> d_j
  for (size_t j = 0; j < fine.size(); ++j) {
    if (j % 2 == 0) {
      every_other.push_back(fine[j]);
      continue;
    }
    const double x0 = fine[j - 1][0].x(), x1 = fine[j][0].x(), x2 = fine[j + 1][0].x();
    const double w = (x1 - x0) / (x2 - x0);
    double d = 0.0;
    for (size_t k = 0; k < fine[j].size(); ++k)
      d = std::max(d, (fine[j][k] - ((1.0 - w) * fine[j - 1][k] + w * fine[j + 1][k])).norm());
    moved[x1] = d;
  }
  HullSpec t = h;
  t.offsets_csv = "lines.csv";
  t.offsets_csv_text = table(every_other, h.stem_head_gff_m.x(), 5);
  const BodyMesh a = parametric_hull_mesh(h), b = hull_mesh(t);
  Validator v;
  b.validate(v);
  ASSERT_TRUE(v.ok()) << v.message();
  double dv_bound = 0.0, ds_bound = 0.0, d_max = 0.0;
  for (const auto& [x, d] : moved) d_max = std::max(d_max, d);
  for (const auto& p : a.panels) {
    const int n = BodyMesh::corner_count(p);
    std::array<Vec3, 4> c;
    for (int i = 0; i < n; ++i) c[size_t(i)] = a.vertices_gff_m[size_t(p[size_t(i)])];
    double d = 0.0, half = 0.0;
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const auto it = moved.find(c[size_t(i)].x());
      if (it == moved.end()) continue;
      d = std::max(d, it->second);
      ++m;
      half += n == 4 ? 0.5 * (c[size_t((i + 3) % 4)] - c[size_t((i + 1) % 4)]).norm()
                     : 0.5 * (c[size_t((i + 2) % 3)] - c[size_t((i + 1) % 3)]).norm();
    }
    if (m == 0) continue;
    const double area =
        0.5 * (n == 4 ? (c[2] - c[0]).cross(c[3] - c[1]) : (c[1] - c[0]).cross(c[2] - c[0])).norm();
    dv_bound += d * area * m / n;
    ds_bound += d * half;
  }
  const double dv = b.volume_m3() - a.volume_m3(), ds = b.area_m2() - a.area_m2();
  std::printf(
      "every other section: %d against %d panels; stations' interpolation error up to %.2e m; volume "
      "%.5f -> %.5f m^3 (change %.2e, bound %.2e); area %.5f -> %.5f m^2 (change %.2e, bound %.2e)\n",
      b.panel_count(), a.panel_count(), d_max, a.volume_m3(), b.volume_m3(), dv, dv_bound, a.area_m2(),
      b.area_m2(), ds, ds_bound);
  EXPECT_LE(std::abs(dv), dv_bound);
  EXPECT_LE(std::abs(ds), ds_bound);
  // The bounds say something: well under the hull's own volume and area (measured 0.4 %
  // and 2.1 %: the area's is loose, 30 x its change, as a sum of each corner's worst case).
  EXPECT_LT(dv_bound, 0.01 * a.volume_m3());
  EXPECT_LT(ds_bound, 0.05 * a.area_m2());
}

// Bad tables: each message names the file (as the project names it), the line, the field,
// the value and the limit; none crashes, through the spec's check and the mesh alike.
TEST(HullOffsets, BadTablesNameTheFileTheLineTheValueAndTheLimit) {
  const std::string box = "x_m,z_m,y_m\n0,0,1\n0,0.5,1\n2,0,1\n2,0.5,1\n4,0,1\n4,0.5,1\n";
  const struct {
    const char* what;
    std::string csv, expect;
  } bad[] = {
      {"empty", "",
       "offsets line 1: header '' (the file is empty or starts with an empty line), violated "
       "constraint: 'x_m,z_m,y_m'"},
      {"header only", "x_m,z_m,y_m\n", "offsets: 0 stations, violated constraint: >= 2"},
      {"a column missing from the header", "x_m,z_m\n0,0\n", "offsets line 1: header 'x_m,z_m', violated"},
      {"a cell missing", "x_m,z_m,y_m\n0,0,1\n0,0.5\n2,0,1\n2,0.5,1\n",
       "offsets line 3 y_m = (missing: 2 cells '0,0.5'), violated constraint: 3 cells x_m,z_m,y_m"},
      {"a cell too many", "x_m,z_m,y_m\n0,0,1,7\n", "offsets line 2: 4 cells '0,0,1,7', violated constraint"},
      {"stations not in increasing x", "x_m,z_m,y_m\n0,0,1\n0,0.5,1\n2,0,1\n2,0.5,1\n1.5,0,1\n1.5,0.5,1\n",
       "offsets line 6 x_m = 1.5, violated constraint: x_m > 2 (the previous station's"},
      {"z not increasing up a station", "x_m,z_m,y_m\n0,0,1\n0,0.5,1\n0,0.4,1\n2,0,1\n2,0.5,1\n",
       "offsets line 4 z_m = 0.4, violated constraint: z_m > 0.5 (the previous point's"},
      {"a station above the waterline", "x_m,z_m,y_m\n0,0,1\n0,0.5,1\n2,0.1,1\n2,0.5,1\n",
       "offsets line 4 z_m = 0.1, violated constraint: z_m = 0"},
      {"a negative half-breadth", "x_m,z_m,y_m\n0,0,1\n0,0.5,-0.2\n2,0,1\n2,0.5,1\n",
       "offsets line 3 y_m = -0.2, violated constraint: y_m >= 0"},
      {"NaN", "x_m,z_m,y_m\n0,0,1\n0,nan,1\n2,0,1\n2,0.5,1\n",
       "offsets line 3 z_m = 'nan', violated constraint: a finite number of at most 1e4 m"},
      {"infinity", "x_m,z_m,y_m\n0,0,1\n0,0.5,inf\n", "offsets line 3 y_m = 'inf', violated constraint"},
      {"1e300", "x_m,z_m,y_m\n0,0,1\n0,0.5,1\n1e300,0,1\n1e300,0.5,1\n",
       "offsets line 4 x_m = '1e300', violated constraint: a finite number of at most 1e4 m"},
      {"text", "x_m,z_m,y_m\n0,0,1\n0,half,1\n", "offsets line 3 z_m = 'half', violated constraint"},
      {"a single point", "x_m,z_m,y_m\n0,0,1\n0,0.5,1\n2,0,1\n",
       "offsets station 1 (x_m = 2): 1 point, violated constraint: >= 2"},
      // A station of zero half-breadth between two others pinches the hull: its panels
      // fold onto the centre plane (the mesh's check names them).
      {"a pinched station", "x_m,z_m,y_m\n0,0,1\n0,0.5,1\n2,0,0\n2,0.5,0\n4,0,1\n4,0.5,1\n", "body 'hull'"},
  };
  for (const auto& b : bad) {
    HullSpec h;
    h.offsets_csv = "lines/bad.csv";
    h.offsets_csv_text = b.csv;
    Validator v;
    h.validate(v);
    const std::string m = v.message();
    EXPECT_NE(m.find("hull.offsets_csv ('lines/bad.csv'): " + b.expect), std::string::npos) << b.what << ":\n"
                                                                                            << m;
    std::printf("%s:%s\n", b.what, m.substr(m.find('\n')).c_str());
    if (std::string(b.what) == "a pinched station") continue;  // the mesh is built; its check refuses it
    try {
      (void)hull_mesh(h);
      ADD_FAILURE() << b.what << ": no ValidationError from hull_mesh";
    } catch (const ValidationError& e) {
      EXPECT_NE(std::string(e.what()).find("hull.offsets_csv ('lines/bad.csv'): " + b.expect),
                std::string::npos)
          << b.what << ":\n"
          << e.what();
    }
  }
  // Through the file: its path in the message.
  const std::filesystem::path dir = tests::scratch_dir("lines");
  { std::ofstream(dir / "bad.csv") << "x_m,z_m,y_m\n0,0,1\n0,0.5,-0.2\n"; }
  try {
    (void)hull_from_offsets_csv(dir / "bad.csv", 4, 4);
    ADD_FAILURE() << "no ValidationError";
  } catch (const ValidationError& e) {
    EXPECT_NE(
        std::string(e.what()).find("offsets file '" + (dir / "bad.csv").string() + "': offsets line 3 y_m"),
        std::string::npos)
        << e.what();
  }
  Validator ok;
  HullSpec good;
  good.offsets_csv = "box.csv";
  good.offsets_csv_text = box;
  good.validate(ok);
  EXPECT_TRUE(ok.ok()) << ok.message();
}

}  // namespace
}  // namespace telltale::bodies
