// SPDX-License-Identifier: GPL-3.0-or-later
// The luff, leech, foot, head and corners named in the STEP file itself, read back
// with OpenCASCADE's XDE reader together with the surface.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <map>

#include "geometry/mesh.h"
#include "geometry/sail.h"
#include "io/atomic_file.h"
#include "io/cad_export.h"
#include "tests/common/scratch.h"

namespace telltale::io {
namespace {

// The paper's Test 2 mould (vertical luff x = y = 0 from z = 1 to 11 m, straight leech) on the
// aero grid, and a smaller second sail to check that names stay with their own face.
StructuredGrid test2_mould(int chord_panels, int span_panels) {
  return geometry::mesh(geometry::MouldSurface(geometry::paper_test2_sail()), chord_panels, span_panels);
}

double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + t * (b - a))).norm();
}

const CadNamedShape* find(const std::vector<CadNamedShape>& all, const std::string& name) {
  const CadNamedShape* hit = nullptr;
  for (const auto& s : all)
    if (s.name == name) {
      EXPECT_EQ(hit, nullptr) << name << " appears twice";
      hit = &s;
    }
  return hit;
}

TEST(StepNames, EdgesCornersAndSurfaceSurviveTheRoundTrip) {
  const auto dir = tests::scratch_dir("step");
  const StructuredGrid main = test2_mould(30, 10), jib = test2_mould(8, 4);
  export_cad(dir / "sails.step", {{"main", main}, {"jib", jib}}, CadFormat::kStep);
  // The main is checked at its grid points and at the mould surface between them (a mesh of
  // twice the density), where the B-spline is not forced through the data.
  std::vector<Vec3> main_check = main.points_gff_m;
  const StructuredGrid fine = test2_mould(60, 20);
  main_check.insert(main_check.end(), fine.points_gff_m.begin(), fine.points_gff_m.end());
  const auto named = read_step_names(dir / "sails.step", {{"main", main_check}, {"jib", jib.points_gff_m}});
  // 1 mm, the tolerance the CAD round trip is held to (sailmakers cut to ~1 mm).
  constexpr double kTol = 1e-3;
  for (const std::string sail : {"main", "jib"}) {
    SCOPED_TRACE(sail);
    const StructuredGrid& g = sail == "main" ? main : jib;
    const CadNamedShape* face = find(named, sail);
    ASSERT_NE(face, nullptr);
    EXPECT_EQ(face->kind, CadShapeKind::kFace);
    EXPECT_LT(face->max_deviation_m, kTol);  // every grid point on the re-read surface
    std::printf("%s: largest distance of the check points to the re-read face %.2e m\n", sail.c_str(),
                face->max_deviation_m);
    const Vec3 tack = g.at(0, 0), clew = g.at(g.ni - 1, 0), head = g.at(0, g.nj - 1),
               peak = g.at(g.ni - 1, g.nj - 1);
    const std::map<std::string, Vec3> corners{{"tack", tack}, {"clew", clew}, {"head", head}, {"peak", peak}};
    for (const auto& [corner, p] : corners) {
      const CadNamedShape* v = find(named, sail + ".corner." + corner);
      ASSERT_NE(v, nullptr) << corner;
      EXPECT_EQ(v->kind, CadShapeKind::kVertex);
      EXPECT_EQ(v->part, sail);
      EXPECT_LT((v->point_gff_m - p).norm(), kTol) << corner;
    }
    // Luff and leech of this mould are straight lines between their corners; the foot and
    // head are horizontal arcs at z = 1 m and z = 11 m.
    const CadNamedShape* luff = find(named, sail + ".edge.luff");
    const CadNamedShape* leech = find(named, sail + ".edge.leech");
    const CadNamedShape* foot = find(named, sail + ".edge.foot");
    const CadNamedShape* top = find(named, sail + ".edge.head");
    ASSERT_TRUE(luff && leech && foot && top);
    for (const auto* e : {luff, leech, foot, top}) EXPECT_EQ(e->kind, CadShapeKind::kEdge) << e->name;
    EXPECT_LT(distance_to_segment(luff->point_gff_m, tack, head), kTol);
    EXPECT_LT(distance_to_segment(leech->point_gff_m, clew, peak), kTol);
    EXPECT_NEAR(foot->point_gff_m.z(), 1.0, kTol);
    EXPECT_NEAR(top->point_gff_m.z(), 11.0, kTol);
    EXPECT_GT(foot->point_gff_m.y(), 0.1);  // the foot's mid point is on the cambered arc, to leeward
  }
  // One face and its 4 edges and 4 corners per sail, nothing else named.
  EXPECT_EQ(named.size(), 2u * 9u);
  // The JSON side file (kept for tools that do not read STEP names) lists the same names.
  write_cad_names(dir / "sails.step.names.json", {{"main", main}, {"jib", jib}}, "sails.step");
  const auto side = nlohmann::json::parse(read_file(dir / "sails.step.names.json"));
  for (const auto& f : side["faces"]) {
    EXPECT_NE(find(named, f["step_names"]["face"].get<std::string>()), nullptr);
    for (const auto& [key, name] : f["step_names"]["edges"].items())
      EXPECT_NE(find(named, name.get<std::string>()), nullptr) << key;
    for (const auto& [key, name] : f["step_names"]["corners"].items())
      EXPECT_NE(find(named, name.get<std::string>()), nullptr) << key;
  }
  write_cad_names(dir / "sails.igs.names.json", {{"main", main}}, "sails.igs");  // IGES: no names in the file
  EXPECT_FALSE(
      nlohmann::json::parse(read_file(dir / "sails.igs.names.json"))["faces"][0].contains("step_names"));
}

}  // namespace
}  // namespace telltale::io
