// SPDX-License-Identifier: GPL-3.0-or-later
// `telltale-cli run PROJECT.json --out DIR`.
#pragma once
#include <string>
#include <vector>

namespace telltale::cli {

struct RunArgs {
  std::string project;
  std::string out_dir;
  int steps = 0;    ///< 0: the project's coupling.max_steps
  int threads = 0;  ///< 0: the OpenMP default
  bool quiet = false;
  std::vector<double> sections;   ///< empty: the project's outputs.section_heights
  double memory_budget_gb = 0.0;  ///< 0: the machine's MemAvailable (coupling/memory.h)
};

/// Returns the process exit status: 0 converged, 1 failure (reason on stderr), 2 bad input,
/// 3 step limit reached without convergence (files complete), 128 + the signal when
/// interrupted (130 for SIGINT; SIGTERM and SIGHUP alike).
int run_command(const RunArgs& args);

}  // namespace telltale::cli
