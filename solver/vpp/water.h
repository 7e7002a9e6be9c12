// SPDX-License-Identifier: GPL-3.0-or-later
// Sea water for the hydrodynamic terms (docs/vpp.md §2).
#pragma once

namespace telltale::vpp {

struct Water {
  double rho_kgm3 = 1025.0;  ///< sea water (the DSYHS regressions are non-dimensional)
  double nu_m2s = 1.19e-6;   ///< sea water at 15 deg C (ITTC fresh/sea water tables: 1.1892e-6)
};

}  // namespace telltale::vpp
