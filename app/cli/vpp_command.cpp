// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp_command.h"

#include <unistd.h>

#include <algorithm>
#include <iostream>

#include "core/validation.h"
#include "io/atomic_file.h"
#include "vpp/boat_reader.h"
#include "vpp/orc_sails.h"
#include "vpp/polar.h"

namespace telltale::cli {

int vpp_command(const VppArgs& args) {
  vpp::BoatFile file;
  try {
    file = vpp::read_boat(args.boat);
    io::ensure_writable_directory(args.out_dir);
  } catch (const std::exception& e) {  // io::IoError, ValidationError: the message says what and where
    std::cerr << "telltale-cli vpp: " << e.what() << "\n";
    return 2;
  }
  for (const auto& w : file.warnings) std::cerr << "warning: " << w << "\n";
  const vpp::OrcSailModel sails(file.boat.rig);
  // A self-rewriting line on a terminal; otherwise a line per tenth of the points.
  const bool tty = isatty(STDERR_FILENO) != 0;
  auto progress = [&](int done, int total) {
    if (args.quiet) return;
    if (tty)
      std::cerr << "\rvpp: " << done << " / " << total << " points" << (done == total ? "\n" : "")
                << std::flush;
    else if (done == total || done % std::max(1, total / 10) == 0)
      std::cerr << "vpp: " << done << " / " << total << " points\n";
  };

  const vpp::Polar polar = vpp::compute_polar(file.boat, sails, {}, progress);
  try {
    vpp::write_polar(args.out_dir, polar);
  } catch (const std::exception& e) {
    std::cerr << "telltale-cli vpp: " << e.what() << "\n";
    return 1;
  }
  int missing = 0;
  for (const auto& p : polar.points) missing += p.point.found ? 0 : 1;
  for (const auto& v : polar.vmg) missing += v.found ? 0 : 1;
  if (!args.quiet)
    std::cerr << "vpp: wrote " << args.out_dir << "/polar.csv and vmg.csv; " << missing
              << " points not found\n";
  return missing == 0 ? 0 : 1;
}

}  // namespace telltale::cli
