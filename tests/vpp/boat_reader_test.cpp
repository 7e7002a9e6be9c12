// SPDX-License-Identifier: GPL-3.0-or-later
// The boat file reader and validate() on the example and on broken copies of it.
#include "vpp/boat_reader.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "io/atomic_file.h"

namespace telltale::vpp {
namespace {

std::string example_text() {
  return io::read_file(std::filesystem::path(TELLTALE_SOURCE_DIR) / "resources/examples/yd40-boat.json");
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

std::string error_of(const std::string& text) {
  try {
    parse_boat(text, "boat.json");
  } catch (const ValidationError& e) {
    return e.what();
  }
  return "";
}

TEST(BoatReader, ExampleIsValidAndInsideTheDsyhsRanges) {
  const BoatFile f = parse_boat(example_text(), "yd40-boat.json");
  EXPECT_TRUE(f.warnings.empty()) << f.warnings.front();
  EXPECT_DOUBLE_EQ(f.boat.hull.lwl_m, 10.02);
  EXPECT_DOUBLE_EQ(f.boat.total_draught_m(), 2.07);  // the book's T
  EXPECT_EQ(f.boat.stability.gz_deg_m.size(), 10u);
  EXPECT_TRUE(validate(f.boat).ok()) << validate(f.boat).message();
}

TEST(BoatReader, OutOfRangeValueNamesFieldValueAndLimit) {
  const std::string m = error_of(replaced(example_text(), "\"lwl_m\": 10.02", "\"lwl_m\": -3"));
  EXPECT_NE(m.find("hull.lwl_m"), std::string::npos) << m;
  EXPECT_NE(m.find("-3"), std::string::npos) << m;
  EXPECT_NE(m.find("1"), std::string::npos) << m;
}

TEST(BoatReader, MissingSectionAndMismatchedGzAreReported) {
  EXPECT_NE(error_of(replaced(example_text(), "\"rudder\"", "\"rutter\"")).find("rudder"), std::string::npos);
  const std::string m = error_of(replaced(example_text(), "0.740, 0.790, 0.770]", "0.740, 0.790]"));
  EXPECT_NE(m.find("gz_m"), std::string::npos) << m;
}

TEST(BoatReader, ValidateCatchesCrossFieldProblems) {
  Boat b = parse_boat(example_text(), "x").boat;
  b.stability.max_heel_deg = 55.0;  // the GZ curve reaches 60 deg: still valid
  EXPECT_TRUE(validate(b).ok());
  b.stability.gz_deg_m.resize(5);    // ends at 20 deg < max heel
  b.hull.waterplane_area_m2 = 40.0;  // > Lwl x Bwl = 31.8
  const std::string m = validate(b).message();
  EXPECT_NE(m.find("stability.gz_deg_m ends at 20"), std::string::npos) << m;
  EXPECT_NE(m.find("hull.waterplane_area_m2"), std::string::npos) << m;
}

TEST(BoatReader, DsyhsRangeWarnings) {
  Boat b = parse_boat(example_text(), "x").boat;
  b.hull.cp = 0.65;
  const auto w = dsyhs_range_warnings(b);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("hull.cp = 0.65"), std::string::npos) << w[0];
}

}  // namespace
}  // namespace telltale::vpp
