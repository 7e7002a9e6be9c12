// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/json_reader.h"

#include <gtest/gtest.h>

#include "io/atomic_file.h"

namespace telltale::io {
namespace {

bool contains(const std::vector<std::string>& v, const std::string& needle) {
  for (const auto& s : v)
    if (s.find(needle) != std::string::npos) return true;
  return false;
}

TEST(JsonText, SyntaxErrorNamesLineAndColumn) {
  try {
    parse_json_text("{\n  \"a\": 1,\n  \"b\": ]\n}", "p.json");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("p.json:3:8"), std::string::npos) << e.what();
  }
}

TEST(JsonText, TruncatedFileIsSaidToBeTruncated) {
  try {
    parse_json_text("{\n  \"a\": {\"b\": 1", "t.json");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("t.json:2:"), std::string::npos) << e.what();
  }
}

TEST(JsonReader, RangeErrorNamesPathValueAndLimit) {
  const auto doc = nlohmann::json::parse(R"({"wind": {"speed_mps": 120}})");
  auto diag = std::make_shared<Diagnostics>();
  {
    JsonReader root(doc, "", diag);
    auto wind = root.object("wind");
    wind.number("speed_mps", 0.0, 60.0, "m/s");
  }
  ASSERT_EQ(diag->errors.size(), 1u);
  EXPECT_EQ(diag->errors[0],
            "wind.speed_mps = 120 m/s, violated constraint: 0 m/s <= wind.speed_mps <= 60 m/s");
}

TEST(JsonReader, UnknownKeysAreReportedWithTheirPath) {
  const auto doc = nlohmann::json::parse(R"({"sails": [{"name": "main", "colour": "red"}], "extra": 1})");
  auto diag = std::make_shared<Diagnostics>();
  {
    JsonReader root(doc, "", diag);
    for (auto& s : root.objects("sails", 1, 4)) s.text("name");
  }
  EXPECT_TRUE(diag->errors.empty());
  EXPECT_TRUE(contains(diag->warnings, "unknown key 'sails[0].colour'"));
  EXPECT_TRUE(contains(diag->warnings, "unknown key 'extra'"));
}

TEST(JsonReader, TypeAndChoiceAndRequiredErrors) {
  const auto doc = nlohmann::json::parse(R"({"n": "ten", "k": 2.5, "kind": "wave", "arr": [1, "x", 9]})");
  auto diag = std::make_shared<Diagnostics>();
  {
    JsonReader root(doc, "", diag);
    root.number("n", 0, 1, "");
    root.integer("k", 0, 10);
    root.choice("kind", {"aero", "coupled"});
    root.numbers("arr", 0.0, 5.0, "m", 1, 10);
    root.text("missing");
  }
  EXPECT_TRUE(contains(diag->errors, "n: expected a number, found string"));
  EXPECT_TRUE(contains(diag->errors, "k: expected an integer, found a fractional number"));
  EXPECT_TRUE(contains(diag->errors, "kind = \"wave\", violated constraint: one of \"aero\", \"coupled\""));
  EXPECT_TRUE(contains(diag->errors, "arr[1]: expected a number"));
  EXPECT_TRUE(contains(diag->errors, "arr[2] = 9 m, violated constraint: 0 m <= arr[2] <= 5 m"));
  EXPECT_TRUE(contains(diag->errors, "missing: required key is missing"));
}

TEST(JsonReader, DefaultsApplyWhenAbsent) {
  const auto doc = nlohmann::json::parse("{}");
  auto diag = std::make_shared<Diagnostics>();
  JsonReader root(doc, "", diag);
  EXPECT_EQ(root.integer("steps", 1, 10, 7), 7);
  EXPECT_DOUBLE_EQ(root.number("x", 0, 1, "", 0.25), 0.25);
  EXPECT_EQ(root.choice("kind", {"aero", "coupled"}, "coupled"), "coupled");
  EXPECT_TRUE(diag->errors.empty());
}

}  // namespace
}  // namespace telltale::io
