// SPDX-License-Identifier: GPL-3.0-or-later
// The exit status of telltale-cli for bad input, as the README's table says: 2 for every
// invalid input (the command line, the project, the output directory), CLI11's own usage
// errors included; the message names what is wrong.
#include <sys/stat.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "process.h"
#include "tests/common/scratch.h"

namespace telltale::cli {
namespace {

namespace fs = std::filesystem;
using testing::run;
using tests::scratch_dir;

std::string example(const std::string& name) {
  return (fs::path(TELLTALE_SOURCE_DIR) / "resources" / "examples" / name).string();
}

#define EXPECT_HAS(text, part) EXPECT_NE((text).find(part), std::string::npos) << (text)

TEST(CliInput, MissingProjectIsExitTwo) {
  const fs::path d = scratch_dir("missing");
  std::string err;
  EXPECT_EQ(run({"run", (d / "no-such.json").string(), "--out", (d / "out").string()}, d, &err), 2);
  EXPECT_HAS(err, "no-such.json");
  EXPECT_FALSE(fs::exists(d / "out"));
}

TEST(CliInput, UsageErrorsAreExitTwo) {
  const fs::path d = scratch_dir("usage");
  const std::string p = example("test1-membrane.json");
  const std::string out = (d / "out").string();
  std::string err;
  EXPECT_EQ(run({"run", p, "--out", out, "--threads", "0"}, d, &err), 2);
  EXPECT_HAS(err, "--threads");
  EXPECT_EQ(run({"run", p, "--out", out, "--sections", "0.5,1.5"}, d, &err), 2);
  EXPECT_HAS(err, "--sections");
  EXPECT_EQ(run({"run", p, "--out", out, "--sections", "half"}, d, &err), 2);
  EXPECT_HAS(err, "--sections");
  EXPECT_EQ(run({"run", p}, d, &err), 2);  // --out is required
  EXPECT_HAS(err, "--out");
  EXPECT_EQ(run({"run", p, "--out", out, "--no-such-option"}, d, &err), 2);
  EXPECT_EQ(run({"no-such-command"}, d, &err), 2);
  EXPECT_FALSE(fs::exists(d / "out"));
  EXPECT_EQ(run({"run", "--help"}, d, &err), 0);
}

TEST(CliInput, BadOutputFolderIsExitTwo) {
  const fs::path d = scratch_dir("outdir");
  io::write_file_atomic(d / "a_file", "x");
  std::string err;
  EXPECT_EQ(run({"run", example("test1-membrane.json"), "--out", (d / "a_file" / "out").string()}, d, &err),
            2);
  EXPECT_HAS(err, "a_file/out");
}

TEST(CliInput, FifoProjectIsRefusedAtOnce) {
  const fs::path d = scratch_dir("fifo");
  ASSERT_EQ(::mkfifo((d / "p.json").c_str(), 0644), 0);
  std::string err;
  EXPECT_EQ(run({"run", (d / "p.json").string(), "--out", (d / "out").string()}, d, &err), 2);
  EXPECT_HAS(err, "it is a FIFO (named pipe), violated constraint: a regular file");
}

// A refusal of the built case names the JSON path, without "Invalid configuration", and
// leaves no output folder.
TEST(CliInput, RefusalOfTheBuiltCaseNamesTheJsonPath) {
  const fs::path d = scratch_dir("built");
  auto doc = nlohmann::json::parse(io::read_file(example("test1-membrane.json")));
  doc["sails"][0]["structure"]["fixed_nodes"] = {{150, 3}};
  io::write_file_atomic(d / "p.json", doc.dump(2));
  std::string err;
  EXPECT_EQ(run({"run", (d / "p.json").string(), "--out", (d / "out").string()}, d, &err), 2);
  EXPECT_HAS(err, "sails[0].structure.fixed_nodes[0] = (150, 3), violated constraint: 0 <= i < ");
  EXPECT_EQ(err.find("Invalid configuration"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d / "out"));
}

}  // namespace
}  // namespace telltale::cli
