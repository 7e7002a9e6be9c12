// SPDX-License-Identifier: GPL-3.0-or-later
// One-dimensional bracketing tools for the VPP: Brent's root finder and a golden-section
// maximiser. Both need no derivative, so the kinks of the tabulated models (linear and
// monotone-cubic tables) do not upset them.
#pragma once
#include <functional>

namespace telltale::vpp {

struct RootResult {
  double x = 0.0;
  double fx = 0.0;
  int evaluations = 0;
  bool bracketed = false;  ///< false: f(a) and f(b) had the same sign, nothing searched
};

/// Brent (1973) on [a, b] with f(a) = fa, f(b) = fb of opposite signs; stops when the
/// bracket is below xtol (absolute) or f = 0 exactly, or after max_evaluations.
RootResult brent_root(const std::function<double(double)>& f, double a, double b, double fa, double fb,
                      double xtol, int max_evaluations = 200);

struct MaxResult {
  double x = 0.0;
  double fx = 0.0;
  int evaluations = 0;
};

/// Golden-section search for the maximum of a unimodal f on [a, b], to a bracket of xtol.
MaxResult golden_max(const std::function<double(double)>& f, double a, double b, double xtol);

}  // namespace telltale::vpp
