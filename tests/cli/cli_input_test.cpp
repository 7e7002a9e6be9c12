// SPDX-License-Identifier: GPL-3.0-or-later
// The exit status of telltale-cli for bad input, as the README's table says: 2 for every
// invalid input (the command line, the project, the output directory), CLI11's own usage
// errors included; the message names what is wrong.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>

#include "io/atomic_file.h"
#include "process.h"
#include "tests/common/scratch.h"

namespace telltale::cli {
namespace {

namespace fs = std::filesystem;
using testing::example;
using testing::run;
using tests::scratch_dir;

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

// An export that fails at the end (here the IGES target is a folder, as a full disk would
// fail it) loses nothing: summary.json is written with the failure and its reason, exit 1.
TEST(CliInput, ExportFailureStillWritesTheSummary) {
  const fs::path d = scratch_dir("export");
  fs::create_directories(d / "out" / "flying_shape.iges");
  std::string err;
  EXPECT_EQ(run({"run", example("test1-membrane.json"), "--out", (d / "out").string(), "--quiet"}, d, &err),
            1);
  EXPECT_HAS(err, "writing flying_shape.iges failed: ");
  const auto summary = nlohmann::json::parse(io::read_file(d / "out" / "summary.json"));
  EXPECT_EQ(summary["termination"], "converged");
  ASSERT_EQ(summary["export_failures"].size(), 1u) << summary["export_failures"].dump();
  EXPECT_EQ(summary["export_failures"][0]["file"], "flying_shape.iges");
  EXPECT_HAS(summary["export_failures"][0]["error"].get<std::string>(), "Is a directory");
  EXPECT_TRUE(fs::exists(d / "out" / "flying_shape.step"));  // the other exports were written
  EXPECT_GT(summary["memory_estimate_bytes"].get<double>(), 0.0);
  for (const auto& e : fs::recursive_directory_iterator(d / "out"))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

// A grid the loader accepts but the memory cannot hold is refused before anything is written,
// with the estimate and the largest grid that fits.
TEST(CliInput, GridBeyondTheMemoryIsRefusedBeforeAnyFile) {
  const fs::path d = scratch_dir("memory");
  auto doc = nlohmann::json::parse(io::read_file(example("test2-trapezoid.json")));
  doc["sails"][0]["grids"]["aero_chord_panels"] = 200;
  doc["sails"][0]["grids"]["aero_span_panels"] = 200;
  // The dense system kept at every size (above the default 8000 unknowns the solve is
  // matrix-free, about 0.2 GB here, and fits: tests/coupling/memory_test.cpp).
  doc["aero"]["matrix_free_above_unknowns"] = 10000000;
  io::write_file_atomic(d / "p.json", doc.dump(2));
  std::string err;
  EXPECT_EQ(
      run({"run", (d / "p.json").string(), "--out", (d / "out").string(), "--memory-budget", "8"}, d, &err),
      2);
  // 40 000 panels: 8 x 40000^2 bytes = 12.8 GB for the matrix, as much for its LU.
  EXPECT_HAS(err, "aero influence matrix 12.8 GB and its LU 12.8 GB for 40000 panels");
  EXPECT_HAS(err, "violated constraint: estimate <= 8.0 GB (--memory-budget)");
  // 2 x 8 k^4 bytes <= 8 GB less the wakes and structure (a few MB): k = 149 (150 needs 8.1 GB).
  EXPECT_HAS(err, "the largest grid that fits: 149 x 149 aero panels per sail (1 sail)");
  EXPECT_FALSE(fs::exists(d / "out"));
  // Without a budget, the machine's available memory is the limit: the sloop's two sails
  // at 200 x 200 need about 100 GB.
  auto sloop = nlohmann::json::parse(io::read_file(example("default-sloop.json")));
  for (auto& s : sloop["sails"]) {
    s["grids"]["aero_chord_panels"] = 200;
    s["grids"]["aero_span_panels"] = 200;
  }
  sloop["aero"]["matrix_free_above_unknowns"] = 10000000;  // dense, as above
  io::write_file_atomic(d / "sloop.json", sloop.dump(2));
  EXPECT_EQ(run({"run", (d / "sloop.json").string(), "--out", (d / "out").string()}, d, &err), 2);
  EXPECT_HAS(err, "(MemAvailable of this machine)");
  EXPECT_FALSE(fs::exists(d / "out"));
}

// A run into a folder removes exactly what the last run's manifest lists and the
// temporaries a killed run left; nothing else.
TEST(CliInput, RerunRemovesOnlyTheLastManifestsFiles) {
  const fs::path d = scratch_dir("manifest");
  const fs::path out = d / "out";
  fs::create_directories(out / "vtp");
  io::write_file_atomic(out / "vtp" / "step_00050_sails.vtp", "stale");
  io::write_file_atomic(out / "notes.txt", "the user's");
  io::write_file_atomic(d / "outside.txt", "not the run's");
  io::write_file_atomic(out / ".history.csv.tmp.Ab12Cd", "killed");
  io::write_file_atomic(out / "manifest.json",
                        R"({"files": ["vtp/step_00050_sails.vtp", "../outside.txt", "/etc/hostname"]})");
  std::string err;
  EXPECT_EQ(run({"run", example("test1-membrane.json"), "--out", out.string(), "--quiet"}, d, &err), 0)
      << err;
  EXPECT_FALSE(fs::exists(out / "vtp" / "step_00050_sails.vtp"));
  EXPECT_FALSE(fs::exists(out / ".history.csv.tmp.Ab12Cd"));
  EXPECT_TRUE(fs::exists(out / "notes.txt"));
  EXPECT_TRUE(fs::exists(d / "outside.txt"));
  const auto manifest = nlohmann::json::parse(io::read_file(out / "manifest.json"));
  std::vector<std::string> files = manifest["files"];
  for (const auto& f : files) EXPECT_TRUE(fs::exists(out / f)) << f;
  for (const char* f :
       {"summary.json", "history.csv", "series.pvd", "flying_shape.step", "flying_shape.step.names.json"})
    EXPECT_NE(std::find(files.begin(), files.end(), f), files.end()) << f;
}

// Two runs never share a folder: the second is refused while the first holds the lock.
TEST(CliInput, FolderInUseIsRefused) {
  const fs::path d = scratch_dir("lock");
  const fs::path out = d / "out";
  fs::create_directories(out);
  const int fd = ::open((out / ".telltale.lock").c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  std::string err;
  EXPECT_EQ(run({"run", example("test1-membrane.json"), "--out", out.string(), "--quiet"}, d, &err), 2);
  EXPECT_HAS(err, "is in use by another run");
  EXPECT_FALSE(fs::exists(out / "summary.json"));
  ::close(fd);
  EXPECT_EQ(run({"run", example("test1-membrane.json"), "--out", out.string(), "--quiet"}, d, &err), 0)
      << err;
}

}  // namespace
}  // namespace telltale::cli
