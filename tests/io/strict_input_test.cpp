// SPDX-License-Identifier: GPL-3.0-or-later
// Strict reading of the project file: every type mismatch, integer overflow, out-of-range
// or non-finite number is refused with its JSON path, the value and the limit; only a
// regular file of bounded size is read; the checks that need the built case (the membrane
// on its grid, the sails above the water after the trim) name the JSON path too.
#include <sys/stat.h>

#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "coupling/runner.h"
#include "io/atomic_file.h"
#include "io/project.h"
#include "tests/common/scratch.h"

namespace telltale::io {
namespace {

namespace fs = std::filesystem;

std::string example_text(const std::string& name) {
  return read_file(fs::path(TELLTALE_SOURCE_DIR) / "resources" / "examples" / name);
}

// The refusal of loading `text` ("" if it loads).
std::string refusal(const std::string& text) {
  try {
    project_from_json_text(text, "p.json");
  } catch (const ProjectError& e) {
    return e.what();
  } catch (const std::exception& e) {
    return std::string("not a ProjectError: ") + e.what();
  }
  return "";
}

std::string edited(const std::function<void(nlohmann::json&)>& edit,
                   const std::string& name = "test2-trapezoid.json") {
  auto doc = nlohmann::json::parse(example_text(name));
  edit(doc);
  return doc.dump(2);
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(StrictInput, FixedNodesThatAreNotAnArrayAreRefused) {
  const std::string e = refusal(edited([](auto& d) { d["sails"][0]["structure"]["fixed_nodes"] = 5; }));
  EXPECT_HAS(e, "sails[0].structure.fixed_nodes: expected an array of nodes [[i, j], ...], found number 5");
}

TEST(StrictInput, ShapeFormatsAsOneStringAreRefused) {
  const std::string e = refusal(edited([](auto& d) { d["outputs"]["shape_formats"] = "obj"; }));
  EXPECT_HAS(e, "outputs.shape_formats: expected an array of names, found string \"obj\"");
}

TEST(StrictInput, UnknownShapeFormatNamesItsChoices) {
  const std::string e = refusal(edited([](auto& d) { d["outputs"]["shape_formats"] = {"obj", 3}; }));
  EXPECT_HAS(e, "outputs.shape_formats[1] = 3, violated constraint: one of \"obj\", \"stl\"");
}

TEST(StrictInput, NodeIndexDoesNotWrap) {
  // 4294967296 = 2^32 became node 0 when read as a 32-bit int.
  const std::string e = refusal(edited([](auto& d) {
    d["sails"][0]["structure"]["fixed_nodes"] = nlohmann::json::array({{4294967296ULL, 0}});
  }));
  EXPECT_HAS(e, "sails[0].structure.fixed_nodes[0] = [4294967296,0], violated constraint: 0 <= i, j <= 200");
  const std::string n = refusal(edited([](auto& d) {
    d["sails"][0]["structure"]["fixed_nodes"] = nlohmann::json::array({{-1, 2.5}});
  }));
  EXPECT_HAS(n, "sails[0].structure.fixed_nodes[0]: expected [i, j], two integers, found array [-1,2.5]");
}

TEST(StrictInput, VersionDoesNotWrap) {
  // 4294967298 = 2^32 + 2 became version 2.
  const std::string e = refusal(edited([](auto& d) { d["version"] = 4294967298ULL; }));
  EXPECT_HAS(e, "version = 4294967298: this file was written by a newer Telltale");
  const std::string f = refusal(edited([](auto& d) { d["version"] = 2.5; }));
  EXPECT_HAS(f, "version: expected an integer format version, found a fractional number 2.5");
}

TEST(StrictInput, IntegerFieldAboveEveryIntegerTypeIsRefusedWithItsValue) {
  const std::string e =
      refusal(edited([](auto& d) { d["coupling"]["max_steps"] = 18446744073709551615ULL; }));
  EXPECT_HAS(e,
             "coupling.max_steps = 18446744073709551615, violated constraint: 1 <= coupling.max_steps <= ");
  const std::string f = refusal(edited([](auto& d) { d["coupling"]["max_steps"] = -9223372036854775807LL; }));
  EXPECT_HAS(f, "coupling.max_steps = -9223372036854775807, violated constraint: 1 <= coupling.max_steps");
}

TEST(StrictInput, NumberNoDoubleHoldsIsRefusedWithItsPathAndLine) {
  std::string text = edited([](auto& d) { d["sails"][0]["structure"]["poisson_ratio"] = 0.123456; });
  const auto at = text.find("0.123456");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 8, "1e400");
  const std::string e = refusal(text);
  EXPECT_HAS(e, "sails[0].structure.poisson_ratio = 1e400, violated constraint: a finite number");
  EXPECT_TRUE(std::regex_search(e, std::regex("p\\.json:[0-9]+:[0-9]+: sails"))) << e;
  EXPECT_EQ(e.find("[json.exception"), std::string::npos) << e;
}

TEST(StrictInput, KeyGivenTwiceIsRefused) {
  std::string text = example_text("test2-trapezoid.json");
  const auto at = text.find("\"poisson_ratio\": 0.3,");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "\"poisson_ratio\": 0.2, ");
  EXPECT_HAS(refusal(text), "sails[0].structure.poisson_ratio: duplicate key");
}

TEST(StrictInput, DeepNestingIsRefused) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  const std::string e = refusal("{\"notes\": " + deep + "}");
  EXPECT_HAS(e, "nested deeper than 64 levels");
}

TEST(StrictInput, PressureTableRowsAreArraysOfNumbers) {
  const std::string e = refusal(edited(
      [](auto& d) {
        d["pressure"] = {
            {"kind", "table"}, {"u", {0.0, 1.0}}, {"v", {0.0, 1.0}}, {"pressure_Pa", {5, {1, "x"}}}};
      },
      "test1-membrane.json"));
  EXPECT_HAS(e, "pressure.pressure_Pa[0]: expected an array of pressures [Pa], found number 5");
  EXPECT_HAS(e, "pressure.pressure_Pa[1][1]: expected a number [Pa], found string \"x\"");
}

TEST(StrictInput, SailNamesArePrintableWithoutPathCharacters) {
  const std::string nl = refusal(edited([](auto& d) { d["sails"][0]["name"] = "main\nv 0 0 0"; }));
  EXPECT_HAS(nl,
             "sails[0].name = \"main\\x0av 0 0 0\": contains a control character (code 10), violated "
             "constraint: 1 to 64 printable characters");
  EXPECT_HAS(refusal(edited([](auto& d) { d["sails"][0]["name"] = "../jib"; })),
             "sails[0].name = \"../jib\": contains the path separator '/'");
  EXPECT_HAS(refusal(edited([](auto& d) { d["sails"][0]["name"] = ""; })), "sails[0].name = \"\": empty");
  EXPECT_HAS(refusal(edited([](auto& d) { d["sails"][0]["name"] = std::string(65, 'a'); })),
             ": 65 bytes long, violated constraint: 1 to 64");
}

TEST(StrictInput, SailNamesAreUnique) {
  const std::string e =
      refusal(edited([](auto& d) { d["sails"][1]["name"] = d["sails"][0]["name"]; }, "default-sloop.json"));
  EXPECT_HAS(e, "sails[1].name = ");
  EXPECT_HAS(e, "violated constraint: unique (sails[0] has the same name");
}

// Only a regular file of bounded size is read, and the refusal comes at once.
TEST(StrictInput, OnlyARegularFileOfBoundedSizeIsRead) {
  const fs::path d = tests::scratch_dir("files");
  const auto error_of = [](const fs::path& p) -> std::string {
    try {
      load_project(p);
    } catch (const ProjectError& e) {
      return e.what();
    }
    return "";
  };
  ASSERT_EQ(::mkfifo((d / "fifo").c_str(), 0644), 0);
  EXPECT_HAS(error_of(d / "fifo"), "it is a FIFO (named pipe), violated constraint: a regular file");
  EXPECT_HAS(error_of("/dev/zero"),
             "'/dev/zero': it is a character device, violated constraint: a regular file");
  EXPECT_HAS(error_of(d), "it is a directory");
  {
    std::ofstream big(d / "spaces.json");
    big << "{";
  }
  fs::resize_file(d / "spaces.json", 200u << 20);  // 200 MiB (sparse: the size is what is checked)
  EXPECT_HAS(error_of(d / "spaces.json"),
             "its size is 209715200 bytes, violated constraint: size <= 67108864 bytes");
}

// The membrane's own refusals (a node outside its grid) name the project file's path.
TEST(StrictInput, MembraneRefusalsNameTheJsonPath) {
  const LoadedProject p = project_from_json_text(edited([](auto& d) {
                                                   d["sails"][0]["structure"]["fixed_nodes"] = {{150, 3}};
                                                 }),
                                                 "p.json");
  try {
    coupling::Runner r(p.project.analysis);
    ADD_FAILURE() << "a fixed node outside the 11 x 11 grid was accepted";
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_EQ(
        e.problems()[0],
        "sails[0].structure.fixed_nodes[0] = (150, 3), violated constraint: 0 <= i < 11 and 0 <= j < 11");
  }
}

// After the trim: a sail heeled into the water is refused, with its heel and leeway.
TEST(StrictInput, SailHeeledBelowTheWaterPlaneIsRefused) {
  const LoadedProject p = project_from_json_text(edited([](auto& d) {
                                                   d["trim"]["heel_deg"] = 45.0;
                                                   d["trim"]["leeway_deg"] = 3.0;
                                                 }),
                                                 "p.json");
  try {
    coupling::Runner r(p.project.analysis);
    ADD_FAILURE() << "a sail heeled below the water plane was accepted";
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_TRUE(std::regex_search(
        e.problems()[0], std::regex("^sails\\[0\\] \\('trapezoid'\\): lowest point z = -[0-9.]+ m at "
                                    "trim.heel_deg = 45 deg, trim.leeway_deg = 3 deg, violated "
                                    "constraint: every sail point on or above the water plane")))
        << e.problems()[0];
  }
  // The same sail upright is above the water (its foot at z = 1 m).
  const LoadedProject upright = project_from_json_text(example_text("test2-trapezoid.json"), "p.json");
  EXPECT_NO_THROW(coupling::Runner r(upright.project.analysis));
}

// Coincident sails (one copied onto the other) are named, not reported later as a runaway
// wake convection speed.
TEST(StrictInput, CoincidentSailsAreRefusedByName) {
  const LoadedProject p = project_from_json_text(edited(
                                                     [](auto& d) {
                                                       d["sails"][1] = d["sails"][0];
                                                       d["sails"][1]["name"] = "copy";
                                                       if (d.contains("trim")) d["trim"].erase("sails");
                                                     },
                                                     "default-sloop.json"),
                                                 "p.json");
  try {
    coupling::Runner r(p.project.analysis);
    ADD_FAILURE() << "two coincident sails were accepted";
  } catch (const ValidationError& e) {
    ASSERT_EQ(e.problems().size(), 1u);
    EXPECT_TRUE(
        std::regex_search(e.problems()[0], std::regex("^sails\\[1\\] \\('copy'\\) lies on sails\\[0\\] "
                                                      "\\('[^']+'\\): every point within 0 m")))
        << e.problems()[0];
  }
  // The sloop as it is: two sails apart.
  const LoadedProject sloop = project_from_json_text(example_text("default-sloop.json"), "p.json");
  EXPECT_NO_THROW(coupling::Runner r(sloop.project.analysis));
}

}  // namespace
}  // namespace telltale::io
