// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/validation.h"
#include <gtest/gtest.h>
#include "core/types.h"

using telltale::Validator;

TEST(Validator, RangeMessageNamesFieldValueAndLimit) {
  Validator v;
  v.in_range("wind.speed_mps", 120.0, 0.0, 60.0, " m/s");
  ASSERT_FALSE(v.ok());
  const std::string m = v.message();
  EXPECT_NE(m.find("wind.speed_mps = 120 m/s"), std::string::npos) << m;
  EXPECT_NE(m.find("0 m/s <= wind.speed_mps <= 60 m/s"), std::string::npos) << m;
}

TEST(Validator, NanIsRejected) {
  Validator v;
  v.positive("sail.foot_chord_m", std::nan(""));
  EXPECT_FALSE(v.ok());
  EXPECT_THROW(v.throw_if_any(), telltale::ValidationError);
}

TEST(StructuredGrid, IndexingIsIFastest) {
  telltale::StructuredGrid g(3, 2);
  g.at(2, 1) = telltale::Vec3(1, 2, 3);
  EXPECT_EQ(g.points_gff_m[5], telltale::Vec3(1, 2, 3));
  EXPECT_EQ(g.panel_count(), 2);
}
