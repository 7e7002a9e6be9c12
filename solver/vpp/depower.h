// SPDX-License-Identifier: GPL-3.0-or-later
// The fastest equilibrium at one true wind over the ORC de-powering controls: the
// largest flat (then reef) whose heel stays within the crew's limit, then the flat of
// maximum boat speed below it (a bounded 1-D search; the general optimiser over
// sheeting / twist / flat / reef is trim_optimizer.h).
#pragma once
#include <string>

#include "vpp/equilibrium.h"

namespace telltale::vpp {

struct DepowerOptions {
  double flat_min = 0.5;    ///< lowest flat tried (the ORC's FLAT is usually >= 0.6)
  double flat_xtol = 1e-3;  ///< golden-section bracket on flat
  double reef_step = 0.1;   ///< reef tried 1, 0.9, ... down to reef_min
  double reef_min = 0.6;
};

struct TrimmedPoint {
  bool found = false;
  std::string reason;  ///< why no trim gives an equilibrium within the heel limit
  SailTrim trim;
  Equilibrium eq;
  int equilibria = 0;  ///< equilibrium solves spent
};

TrimmedPoint fastest_trim(const EquilibriumSolver& solver, double tws_mps, double twa_rad,
                          double max_heel_rad, const DepowerOptions& options = {});

}  // namespace telltale::vpp
