// SPDX-License-Identifier: GPL-3.0-or-later
// One interval of the integral boundary-layer march (docs/theory.md §4): the momentum
// integral, the kinetic-energy shape-parameter equation and (turbulent) the shear-stress
// lag equation, differenced across the interval with the trapezoidal rule in logarithmic
// variables (Drela & Giles 1987 §III), solved by Newton's method.
#pragma once
#include <limits>
#include <optional>

#include "boundary_layer/closures.h"

namespace telltale::boundary_layer {

enum class Regime { kLaminar, kTurbulent };

/// The boundary layer at one point of the march.
struct LayerState {
  double s_m = 0.0;
  double ue_mps = 0.0;  ///< edge velocity the layer sees (the prescribed one in direct mode)
  double theta_m = 0.0;
  double h = 2.59;
  double sqrt_ctau = 0.0;  ///< turbulent shear stress^(1/2) (lag equation)
  double n_amp = 0.0;      ///< laminar amplification exponent N
  Regime regime = Regime::kLaminar;
  /// What the Newton solves need of this state, kept so that each is computed once
  /// (docs/boundary-layer.md "Cost"): its closure in its regime and ln H* as the solve that
  /// produced it left them (its last residual's), and the logarithms of theta, ue and
  /// sqrt_ctau of a sub-step starting here. Each is used only while h, theta, ue, sqrt_ctau,
  /// the regime and nu are the ones it belongs to (the key). The values are those computed
  /// afresh to round-off (the solve's turbulent closure takes ln Re_theta from its unknowns); a
  /// solve's result carries its converged unknowns as the logarithms and a predictor's guess
  /// the ones it was extrapolated in (the fields are their exp).
  struct Cache {
    bool has_closure = false, has_logs = false;
    Closure closure{};
    double ln_h_star = 0.0, ln_theta_m = 0.0, ln_ue_mps = 0.0, ln_sqrt_ctau = 0.0;
    double h = 0.0, theta_m = 0.0, ue_mps = 0.0, sqrt_ctau = 0.0, nu_m2s = 0.0;
    Regime regime = Regime::kLaminar;
  } cache;
  /// The e^N envelope's dN/ds [1/m] at this state as advance_amplification() computed it,
  /// with the h, theta and ue it belongs to (reused as the next interval's start value).
  double n_rate_per_m = std::numeric_limits<double>::quiet_NaN();
  double nr_h = 0.0, nr_theta_m = 0.0, nr_ue_mps = 0.0;
};

/// Skin friction of a state (closure of its regime).
double skin_friction(const LayerState& x, double nu_m2s);

/// x with its cache (LayerState::cache) filled for the sub-steps that start at it: the
/// closure (unless the solve's is still valid) and the logarithms. Every solve from the
/// result reuses them (the inverse search solves many from one state).
LayerState with_start_cache(const LayerState& x, double nu_m2s);

/// Whether x's cache belongs to x's present fields (and nu).
bool cache_valid(const LayerState& x, double nu_m2s);

/// Whether with_start_cache(x) would return x unchanged (its closure and logarithms are there).
bool has_start_cache(const LayerState& x, double nu_m2s);

/// Direct mode: U_e at s2 is given; solves theta, H (and sqrt_ctau). Empty when Newton
/// does not converge (near the Goldstein singularity). guess: where Newton starts (the
/// march's extrapolation of the last sub-steps, whose cache may carry the logarithms it was
/// extrapolated in); null: a flat-plate growth from a.
std::optional<LayerState> step_direct(const LayerState& a, double s2_m, double ue2_mps, double nu_m2s,
                                      const LayerState* guess = nullptr);

/// Inverse mode: H at s2 is given; solves theta, U_e (and sqrt_ctau).
std::optional<LayerState> step_inverse(const LayerState& a, double s2_m, double h2, double nu_m2s,
                                       const LayerState* guess = nullptr);

/// Advances the laminar amplification exponent across the interval (trapezoidal rule on
/// the envelope rate, docs/validation.md C3); b's other fields are already solved.
/// Also keeps b's rate in b (n_rate_per_m) for the next interval.
double advance_amplification(const LayerState& a, LayerState& b, double nu_m2s);

}  // namespace telltale::boundary_layer
