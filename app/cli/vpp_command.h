// SPDX-License-Identifier: GPL-3.0-or-later
// `telltale-cli vpp BOAT.json --out DIR`: the ORC-sail polar of a boat file, written as
// DIR/polar.csv and DIR/vmg.csv, with progress on stderr.
#pragma once
#include <string>

namespace telltale::cli {

struct VppArgs {
  std::string boat;
  std::string out_dir;
  bool quiet = false;
};

/// Exit status: 0 every point found, 1 some points not found (marked in polar.csv with
/// their reason), 2 bad input (message on stderr).
int vpp_command(const VppArgs& args);

}  // namespace telltale::cli
