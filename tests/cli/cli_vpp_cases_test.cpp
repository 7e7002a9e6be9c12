// SPDX-License-Identifier: GPL-3.0-or-later
// Telltale's best-trim table built through the sweep machinery (`telltale-cli vpp --jobs`,
// vpp/best_trim_cases.h) against the serial path (`telltale-cli vpp --trim-only`), both
// with awa_start "drawn" and one solver thread: the gathered table must be the serial one
// to the last written digit, column by column, except the wall time. Coarse sloop (12 x 5
// panels per sail, two AWAs, 9 runs each): minutes of coupled runs, labelled heavy.
// Then the same cases through the Slurm scripts of `telltale-cli vpp --slurm`: run by a
// shell as an array task would, and (as root, where scripts/slurm-one-node.sh starts a
// cluster) submitted to a real one-node cluster; both tables equal the local one.
#include <gtest/gtest.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <regex>
#include <sstream>

#include "coupling/case.h"
#include "io/atomic_file.h"
#include "process.h"
#include "tests/common/one_node_cluster.h"
#include "tests/common/scratch.h"

namespace telltale::cli {
namespace {

namespace fs = std::filesystem;
using testing::example;
using testing::read_csv;
using testing::run;
using tests::scratch_dir;

// The project's table runs at the case's own run convergence (coupling.force_tolerance_rel,
// 1e-3) in place of vpp.run_force_tolerance_rel's 2e-4 (1.6 x the coupled steps): what is
// checked is that two paths through the machinery give the same table to the last digit,
// which holds at any convergence.
nlohmann::json coarse_vpp_project_at_the_cases_tolerance() {
  auto doc = testing::coarse_vpp_project();
  doc["vpp"]["run_force_tolerance_rel"] =
      doc["coupling"].value("force_tolerance_rel", coupling::CouplingOptions{}.force_tolerance_rel);
  return doc;
}

// Two VPP output folders hold the same table: best_trim.csv and orc_coefficients.csv to the
// last written digit in every column but the wall time.
void expect_same_tables(const fs::path& a_dir, const fs::path& b_dir) {
  for (const char* file : {"best_trim.csv", "orc_coefficients.csv"}) {
    const auto a = read_csv(a_dir / file), b = read_csv(b_dir / file);
    ASSERT_EQ(a.size(), 3u) << file;  // header + 2 AWAs
    ASSERT_EQ(b.size(), a.size()) << file;
    for (size_t r = 0; r < a.size(); ++r) {
      ASSERT_EQ(a[r].size(), b[r].size()) << file << " row " << r;
      for (size_t c = 0; c < a[r].size(); ++c) {
        if (a[0][c] != "wall_s") {
          EXPECT_EQ(a[r][c], b[r][c]) << file << " row " << r << " " << a[0][c];
        }
      }
    }
  }
}

// ... and the same polar: the tables as above, polar.csv and vmg.csv byte for byte.
void expect_same_outputs(const fs::path& a_dir, const fs::path& b_dir) {
  expect_same_tables(a_dir, b_dir);
  for (const char* file : {"polar.csv", "vmg.csv"}) {
    ASSERT_TRUE(fs::exists(b_dir / file)) << b_dir / file;
    EXPECT_EQ(io::read_file(a_dir / file), io::read_file(b_dir / file)) << file;
  }
}

TEST(CliVppCases, TheSweepCasesGatherIntoTheSerialTable) {
  const fs::path d = scratch_dir("vpp_cases");
  auto doc = coarse_vpp_project_at_the_cases_tolerance();
  doc["vpp"]["awa_start"] = "drawn";
  io::write_file_atomic(d / "p.json", doc.dump(2));
  std::string err;
  ASSERT_EQ(run({"vpp", (d / "p.json").string(), "--trim-only", "--threads", "1", "--quiet", "--out",
                 (d / "serial").string()},
                d / "serial-log", &err),
            0)
      << err;
  const int status = run({"vpp", (d / "p.json").string(), "--jobs", "2", "--out", (d / "cases").string()},
                         d / "cases-log", &err);
  EXPECT_TRUE(status == 0 || status == 1) << err;  // 1: polar points outside the table's reach
  EXPECT_NE(err.find("best-trim cases 2 / 2 done (0 failed"), std::string::npos) << err;
  EXPECT_TRUE(fs::exists(d / "cases" / "polar.csv"));
  ASSERT_NO_FATAL_FAILURE(expect_same_tables(d / "serial", d / "cases"));
  // A rerun finds every case complete (its marker) and runs none: the markers, which
  // carry each case's start time, are unchanged byte for byte.
  const fs::path marker = d / "cases" / "cases" / "case-00000" / "done.json";
  const std::string before = io::read_file(marker);
  ASSERT_TRUE(run({"vpp", (d / "p.json").string(), "--jobs", "2", "--out", (d / "cases").string()},
                  d / "rerun-log", &err) <= 1)
      << err;
  EXPECT_NE(err.find("best-trim cases 2 / 2 done"), std::string::npos) << err;
  EXPECT_EQ(io::read_file(marker), before);
}

TEST(CliVppCases, TheSlurmScriptsAndAOneNodeClusterGiveTheLocalTableToTheLastDigit) {
  const fs::path d = scratch_dir("vpp_slurm");
  auto doc = coarse_vpp_project_at_the_cases_tolerance();
  doc["vpp"]["max_evaluations"] = 3;  // the machinery, not an optimum: 3 runs per AWA
  io::write_file_atomic(d / "p.json", doc.dump(2));
  const std::string p = (d / "p.json").string();
  std::string err, out;
  int status =
      run({"vpp", p, "--jobs", "2", "--quiet", "--out", (d / "local").string()}, d / "local-log", &err);
  ASSERT_TRUE(status == 0 || status == 1) << err;  // 1: polar points outside the table's reach

  // The dry run's scripts, run by a shell as Slurm would: each array task, then the table job.
  ASSERT_EQ(run({"vpp", p, "--slurm", "--dry-run", "--out", (d / "script").string()}, d / "script-log", &err),
            0)
      << err;
  const fs::path slurm = d / "script" / "slurm";
  for (int k = 0; k < 2; ++k) {
    const std::string cmd = "SLURM_ARRAY_TASK_ID=" + std::to_string(k) + " SLURM_CPUS_PER_TASK=1 bash '" +
                            (slurm / "array.sbatch").string() + "' >'" + (d / "task.log").string() + "' 2>&1";
    const int st = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0)
        << "task " << k << ": " << io::read_file(d / "task.log");
  }
  const int st = std::system(
      ("bash '" + (slurm / "gather.sbatch").string() + "' >'" + (d / "gather.log").string() + "' 2>&1")
          .c_str());
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) <= 1) << io::read_file(d / "gather.log");
  expect_same_outputs(d / "local", d / "script");

  // A real one-node cluster: the array, then the dependent table job.
  if (::geteuid() != 0) GTEST_SKIP() << "a Slurm cluster needs root (slurmd runs the jobs as their user)";
  tests::OneNodeCluster cluster(d / "cluster");
  if (!cluster.started) GTEST_SKIP() << "Slurm cannot start here: " << cluster.why_not;
  ::setenv("SLURM_CONF", (cluster.dir / "slurm.conf").c_str(), 1);  // for sbatch, squeue and the jobs
  ASSERT_EQ(run({"vpp", p, "--slurm", "--out", (d / "cluster-out").string()}, d / "submit-log", &err, &out),
            0)
      << err;
  EXPECT_NE(err.find("2 best-trim cases in 2 array tasks; 2 hold incomplete cases: --array=0-1"),
            std::string::npos)
      << err;
  const std::string ids = std::regex_replace(out, std::regex("\n"), "");
  ASSERT_TRUE(std::regex_match(ids, std::regex("\\d+ \\d+"))) << out;
  std::string held;
  ASSERT_TRUE(tests::wait_for_jobs(ids, &held)) << "a job cannot start:\n"
                                                << held << "logs in " << (cluster.dir / "log");
  ASSERT_TRUE(fs::exists(d / "cluster-out" / "best_trim.csv"))
      << "the table job wrote no table; logs in " << (d / "cluster-out" / "slurm" / "logs");
  expect_same_outputs(d / "local", d / "cluster-out");
  // Every case complete: a resubmission submits nothing and computes the polar here.
  status = run({"vpp", p, "--slurm", "--out", (d / "cluster-out").string()}, d / "resubmit-log", &err);
  EXPECT_TRUE(status == 0 || status == 1) << err;
  EXPECT_NE(err.find("every case is complete; nothing submitted"), std::string::npos) << err;
}

}  // namespace
}  // namespace telltale::cli
