// SPDX-License-Identifier: GPL-3.0-or-later
// `telltale-cli sweep SWEEP.json --out DIR`: the sweep's cases on this machine (a pool of
// `telltale-cli run` processes) or, with --slurm, as a Slurm job array. docs/sweep-format.md.
#pragma once
#include <string>

namespace telltale::cli {

struct SweepArgs {
  std::string sweep;
  std::string out_dir;
  int jobs = 0;     ///< 0: the cores
  int threads = 0;  ///< solver threads per case; 0: 1 when jobs > 1, else the cores
  bool retry_failed = false;
  bool quiet = false;
  bool slurm = false;
  bool dry_run = false;
  long chunk = -1;  ///< >= 0: only the cases of this chunk (a Slurm array task)
  bool no_gather = false;
  bool gather_only = false;
  std::string telltale;  ///< the executable on the cluster nodes ("": the sweep file's, else this one)
};

/// Exit status: 0 every case complete and none failed; 1 some cases failed (the table
/// says why); 2 bad sweep file or unwritable output (message on stderr); 4 some cases
/// incomplete (interrupted; rerun to finish them); 130 stopped by SIGINT.
int sweep_command(const SweepArgs& args);

}  // namespace telltale::cli
