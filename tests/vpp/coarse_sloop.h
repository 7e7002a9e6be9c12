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
  // One solver thread: ctest runs two tests at once on CI's two cores, and with the OpenMP
  // default (2 here) each test's threads spin waiting for each other on a 60-panel lattice.
  // The smoothness test's table: 115.8 s of CPU at 2 threads, 17.3 s at 1, every printed
  // digit the same (2026-12-25, load 13).
  c.aero.threads = 1;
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

/// `o` with the table's runs converged to the case's own coupling.force_tolerance_rel
/// (1e-3) in place of vpp.run_force_tolerance_rel (2e-4, 1.6 x the coupled steps), for the
/// tests whose assertions do not depend on what 2e-4 is for: the 1-2 % of the drive by which
/// two paths to one trim differ at 1e-3 (docs/vpp.md §5.1c). Each such test says why beside it.
inline BestTrimOptions at_the_cases_tolerance(BestTrimOptions o, const coupling::Case& c) {
  o.run_force_tolerance_rel = c.coupling.force_tolerance_rel;
  return o;
}

}  // namespace telltale::vpp::test
