// SPDX-License-Identifier: GPL-3.0-or-later
// The best-trim tests' sail set: the default sloop on a coarse 12 x 5 aero grid, relaxing
// from step 20, at most 80 steps, so that one optimiser evaluation takes seconds.
#pragma once
#include <filesystem>

#include "coupling/runner.h"
#include "io/project.h"
#include "vpp/best_trim.h"

namespace telltale::vpp::test {

inline coupling::Case coarse_sloop() {
  coupling::Case c =
      io::load_project(std::filesystem::path(TELLTALE_SOURCE_DIR) / "resources/examples/default-sloop.json")
          .project.analysis;
  for (auto& s : c.sails) {
    s.aero_chord_panels = 12;
    s.aero_span_panels = 5;
  }
  c.coupling.relaxation_start_step = 20;
  c.coupling.max_steps = 80;
  return c;
}

/// The VPP example (resources/examples/sloop-vpp.json: the default sloop and its boat) as
/// bench/vpp_coarse_project.py makes it: 12 x 5 aero panels per sail, relaxation from step
/// 20, at most 60 steps per run.
inline io::LoadedProject coarse_sloop_vpp() {
  io::LoadedProject lp =
      io::load_project(std::filesystem::path(TELLTALE_SOURCE_DIR) / "resources/examples/sloop-vpp.json");
  for (auto& s : lp.project.analysis.sails) {
    s.aero_chord_panels = 12;
    s.aero_span_panels = 5;
  }
  lp.project.analysis.coupling.relaxation_start_step = 20;
  lp.project.analysis.coupling.max_steps = 60;
  return lp;
}

/// Two AWAs (25 and 40 deg) at 8 m/s, no heeling-moment limit, 14 evaluations: the
/// machinery's checks, not a converged optimum.
inline BestTrimOptions small_options() {
  BestTrimOptions o;
  o.awa_deg = {25.0, 40.0};
  o.aws_mps = {8.0};
  o.heeling_moment_limit_Nm = 1e7;  // no limit: the drive's own optimum
  o.max_evaluations = 14;           // the 7 variables' first simplex and a few steps
  return o;
}

}  // namespace telltale::vpp::test
