// SPDX-License-Identifier: GPL-3.0-or-later
// `telltale-cli run` of a trim that lays one sail on the other (aero/sail_gap.h): refused as
// the case is built, exit 2, the message naming both sails, the gap and the limit, and no
// output folder; no run to diverge. The trim is the one the best-trim table's optimiser
// once tried at 30 deg AWA (docs/vpp.md §5.1c, tests/vpp/sail_gap_test.cpp).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>

#include "io/atomic_file.h"
#include "process.h"
#include "tests/common/scratch.h"

namespace telltale::cli {
namespace {

namespace fs = std::filesystem;
using testing::run;
using tests::scratch_dir;

TEST(CliTouchingSails, APlainRunOfATouchingTrimIsRefusedBeforeAnyFile) {
  const fs::path d = scratch_dir("touching");
  auto doc = testing::coarse_vpp_project();
  doc["wind"] = {{"mode", "apparent"}, {"apparent_angle_deg", 30.0}, {"apparent_speed_mps", 8.0}};
  doc["trim"]["sails"] = {
      {{"sheeting_delta_deg", 6.948}, {"twist_delta_deg", 6.516}, {"camber_scale", 0.981}},
      {{"sheeting_delta_deg", -3.315}, {"twist_delta_deg", -4.0}, {"camber_scale", 0.690}}};
  io::write_file_atomic(d / "p.json", doc.dump(2));
  std::string err;
  EXPECT_EQ(run({"run", (d / "p.json").string(), "--out", (d / "out").string()}, d, &err), 2) << err;
  EXPECT_TRUE(
      std::regex_search(err, std::regex("cannot run project '.*p.json':\n  sails\\[0\\] \\('main'\\) and "
                                        "sails\\[1\\] \\('genoa'\\) come within [0-9.e-]+ m of each other "
                                        "\\([0-9.e-]+ panels of [0-9.]+ m\\), violated constraint: gap >= "
                                        "aero.wake_standoff_fraction = 0.1 panel")))
      << err;
  EXPECT_EQ(err.find("diverged"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d / "out"));
  // The same project with the drawn trim runs (one step here: the refusal is the only
  // question).
  doc["trim"].erase("sails");
  io::write_file_atomic(d / "p.json", doc.dump(2));
  EXPECT_EQ(run({"run", (d / "p.json").string(), "--steps", "1", "--quiet", "--out", (d / "out").string()}, d,
                &err),
            3)  // 3: ran to its step limit without converging (README: exit status)
      << err;
  EXPECT_TRUE(fs::exists(d / "out" / "summary.json"));
}

}  // namespace
}  // namespace telltale::cli
