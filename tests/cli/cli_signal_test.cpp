// SPDX-License-Identifier: GPL-3.0-or-later
// SIGINT and SIGTERM inside a long step: the first coupled step of a 150 x 150 structures
// grid (one sparse factorisation of its 68 000-unknown tangent takes tens of seconds) is
// stopped inside the step, the process exits with 128 + the signal, summary.json and
// history.csv hold the complete steps, and no temporary file is left. A second signal
// stops at once. The exit latency is printed (no wall-clock limit: the machine is shared).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <sstream>
#include <thread>

#include "io/atomic_file.h"
#include "process.h"
#include "tests/common/scratch.h"

namespace telltale::cli {
namespace {

namespace fs = std::filesystem;
using tests::scratch_dir;

fs::path fine_grid_project(const fs::path& d) {
  auto doc = nlohmann::json::parse(
      io::read_file(fs::path(TELLTALE_SOURCE_DIR) / "resources" / "examples" / "test2-trapezoid.json"));
  doc["sails"][0]["grids"]["structure_chord_intervals"] = 150;
  doc["sails"][0]["grids"]["structure_span_intervals"] = 150;
  doc["coupling"]["relaxation_start_step"] = 2;  // step 2 is the first coupled step
  doc["coupling"]["max_steps"] = 4;
  io::write_file_atomic(d / "fine.json", doc.dump(2));
  return d / "fine.json";
}

size_t lines_of(const fs::path& p) {
  std::istringstream in(io::read_file(p));
  size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

void expect_no_temporaries(const fs::path& out) {
  for (const auto& e : fs::recursive_directory_iterator(out))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

// Starts the run and waits until step 1 (aero only) is in history.csv: step 2 is running.
testing::Child start_and_reach_the_coupled_step(const fs::path& d, const fs::path& out) {
  testing::Child c =
      testing::spawn({"run", fine_grid_project(d).string(), "--out", out.string(), "--quiet"}, d);
  while (!(fs::exists(out / "history.csv") && lines_of(out / "history.csv") >= 2))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));  // well inside the structural update
  return c;
}

void stop_inside_the_step(int sig, const char* name) {
  const fs::path d = scratch_dir(name);
  const fs::path out = d / "out";
  testing::Child c = start_and_reach_the_coupled_step(d, out);
  const auto t0 = std::chrono::steady_clock::now();
  ::kill(c.pid, sig);
  const int status = c.wait();
  const double latency_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s: exit %.3f s after the signal\n", name, latency_s);
  ::testing::Test::RecordProperty("exit_latency_s", std::to_string(latency_s));
  EXPECT_EQ(status, 128 + sig) << c.stderr_text();
  // Inside step 2 whichever part of it is running: the wait above aims at its structural
  // update, but on a loaded machine under the sanitizers step 2's aero solve can outlast it
  // (seen in a fresh-clone ASan pass: "cancelled after step 1"), and with the UMFPACK tangent
  // the update can be over before the signal, which then lands in the step's wake convection
  // ("... of step 2; results of step 1", seen in a fresh-clone ASan pass too).
  const std::string err = c.stderr_text();
  EXPECT_TRUE(err.find("cancelled during the structure") != std::string::npos ||
              err.find("cancelled after step 1") != std::string::npos ||
              err.find("of step 2; results of step 1") != std::string::npos)
      << err;
  const auto summary = nlohmann::json::parse(io::read_file(out / "summary.json"));
  EXPECT_EQ(summary["termination"], "cancelled");
  EXPECT_EQ(summary["steps"], 1);                // the step in progress is dropped
  EXPECT_EQ(lines_of(out / "history.csv"), 2u);  // header + step 1
  expect_no_temporaries(out);
}

TEST(CliSignals, SigintInsideTheFirstCoupledStepOfAFineGrid) {
  stop_inside_the_step(SIGINT, "int");
}

TEST(CliSignals, SigtermInsideTheFirstCoupledStepOfAFineGrid) {
  stop_inside_the_step(SIGTERM, "term");
}

// Two signals in a row: the second ends the process at once; what was written is complete.
TEST(CliSignals, SecondSignalStopsAtOnce) {
  const fs::path d = scratch_dir("twice");
  const fs::path out = d / "out";
  testing::Child c = start_and_reach_the_coupled_step(d, out);
  ::kill(c.pid, SIGHUP);
  ::kill(c.pid, SIGHUP);
  EXPECT_EQ(c.wait(), 128 + SIGHUP) << c.stderr_text();
  EXPECT_GE(lines_of(out / "history.csv"), 2u);
  if (fs::exists(out / "summary.json")) {  // complete if it was written at all
    EXPECT_NO_THROW(nlohmann::json::parse(io::read_file(out / "summary.json")));
  }
  expect_no_temporaries(out);
}

}  // namespace
}  // namespace telltale::cli
