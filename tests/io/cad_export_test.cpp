// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/cad_export.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include "io/atomic_file.h"
#include "tests/common/scratch.h"

namespace telltale::io {
namespace {

// A cambered, twisted, tapered trapezoid (Test 2 proportions: foot 5 m, head 2 m,
// luff 10 m, circular-arc camber 12.5%), sampled on a 31 x 11 grid.
StructuredGrid cambered_sail(int ni, int nj) {
  StructuredGrid g(ni, nj);
  for (int j = 0; j < nj; ++j) {
    const double v = double(j) / (nj - 1);
    const double chord = 5.0 - 3.0 * v, twist = 0.2 * v;
    for (int i = 0; i < ni; ++i) {
      const double u = double(i) / (ni - 1);
      const double x = u * chord, y = 4.0 * 0.125 * chord * u * (1.0 - u);
      g.at(i, j) = Vec3(x * std::cos(twist) - y * std::sin(twist), x * std::sin(twist) + y * std::cos(twist),
                        1.0 + 10.0 * v);
    }
  }
  return g;
}

// Points between the interpolated grid points: mid-cell samples of the same analytic
// surface, where the B-spline is not forced through the data.
std::vector<Vec3> mid_cells(int ni, int nj) {
  const StructuredGrid fine = cambered_sail(2 * ni - 1, 2 * nj - 1);
  std::vector<Vec3> pts;
  for (int j = 1; j < fine.nj; j += 2)
    for (int i = 1; i < fine.ni; i += 2) pts.push_back(fine.at(i, j));
  return pts;
}

class CadRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(CadRoundTrip, ReReadSurfaceMatchesTheGridToOneMillimetre) {
  const auto dir = tests::scratch_dir("cad");
  const auto file = dir / (std::string("sail.") + GetParam());
  const StructuredGrid g = cambered_sail(31, 11);
  const CadFormat fmt = std::string(GetParam()) == "step" ? CadFormat::kStep : CadFormat::kIges;
  export_cad(file, {{"main", g}, {"jib", cambered_sail(11, 6)}}, fmt);
  ASSERT_EQ(cad_face_count(file), 2);
  // Requirement: "re-reading an exported STEP gives the same surface to 1 mm".
  EXPECT_LT(max_deviation_from_cad_m(file, 0, g.points_gff_m), 1e-3);
  // Between the grid points the cubic interpolant of a smooth arc surface is far
  // closer than 1 mm on this 31 x 11 grid (cell 0.17 m x 1 m).
  EXPECT_LT(max_deviation_from_cad_m(file, 0, mid_cells(31, 11)), 1e-3);
}

INSTANTIATE_TEST_SUITE_P(Formats, CadRoundTrip, ::testing::Values("step", "iges"));

TEST(CadNames, SideFileNamesEdgesAndCorners) {
  const auto dir = tests::scratch_dir("names");
  const StructuredGrid g = cambered_sail(5, 4);
  write_cad_names(dir / "sail.json", {{"main", g}}, "sail.step");
  const auto doc = nlohmann::json::parse(read_file(dir / "sail.json"));
  EXPECT_EQ(doc["faces"][0]["name"], "main");
  EXPECT_EQ(doc["faces"][0]["edges"]["luff"], "u = u_min");
  EXPECT_DOUBLE_EQ(doc["faces"][0]["corners"]["head"][2].get<double>(), 11.0);  // luff top at z = 1 + 10 m
}

TEST(CadExport, NonFiniteGridIsRefused) {
  const auto dir = tests::scratch_dir("nan");
  StructuredGrid g = cambered_sail(4, 4);
  g.at(1, 1).x() = std::nan("");
  EXPECT_THROW(export_cad(dir / "x.step", {{"main", g}}, CadFormat::kStep), IoError);
  EXPECT_FALSE(std::filesystem::exists(dir / "x.step"));
}

}  // namespace
}  // namespace telltale::io
