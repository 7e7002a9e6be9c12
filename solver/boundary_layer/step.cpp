// SPDX-License-Identifier: GPL-3.0-or-later
#include "boundary_layer/step.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "boundary_layer/closures.h"

namespace telltale::boundary_layer {
namespace {

Closure closure_of(const LayerState& x, double nu) {
  const double re_theta = x.ue_mps * x.theta_m / nu;
  return x.regime == Regime::kLaminar ? laminar_closure(x.h, re_theta)
                                      : turbulent_closure(x.h, re_theta, x.theta_m, x.sqrt_ctau);
}

// The unknowns: x0 = ln theta, x1 = H (direct) or ln ue (inverse), x2 = ln sqrt_ctau.
enum class Mode { kDirect, kInverse };

// What stays fixed during the iterations of one interval a -> b: a, its closure in b's
// regime and the logarithms of its state (the residuals take ln theta, ln ue and
// ln sqrt_ctau of b from the unknowns instead of from b, one log each fewer).
struct Fixed {
  const LayerState& a;
  Closure ca;
  Mode mode;
  double nu;
  double ln_theta_a, ln_ue_a, ln_h_star_a, ln_s_a;
  double ln_ue_b;  // direct mode: the prescribed edge velocity's
};

// Residuals of the interval a -> b; closures averaged over the two ends (trapezoidal).
Eigen::Vector3d residuals(const Fixed& f, const LayerState& b, const Eigen::Vector3d& x) {
  const LayerState& a = f.a;
  const Closure& ca = f.ca;
  const Closure cb = closure_of(b, f.nu);
  const double ds = b.s_m - a.s_m;
  const double theta = 0.5 * (a.theta_m + b.theta_m), h = 0.5 * (a.h + b.h);
  const double cf2 = 0.25 * (ca.cf + cb.cf);
  const double dlog_ue = (f.mode == Mode::kDirect ? f.ln_ue_b : x[1]) - f.ln_ue_a;
  Eigen::Vector3d r;
  // Momentum integral: d(ln theta) + (H + 2) d(ln ue) = Cf/2 ds / theta.
  r[0] = (x[0] - f.ln_theta_a) + (h + 2.0) * dlog_ue - cf2 * ds / theta;
  // Kinetic-energy shape equation: d(ln H*) + (1 - H) d(ln ue) = (2 CD / H* - Cf/2) ds / theta.
  const double src = 0.5 * (ca.cd / ca.h_star + cb.cd / cb.h_star) * 2.0 - cf2;
  r[1] = (std::log(cb.h_star) - f.ln_h_star_a) + (1.0 - h) * dlog_ue - src * ds / theta;
  if (b.regime == Regime::kLaminar) {
    r[2] = 0.0;
    return r;
  }
  // Lag equation (Drela 1989): 2 d(ln S) = 5.6 (S_eq - S) ds / delta
  //   + 2 [4 / (3 delta*) (Cf/2 - ((H - 1) / (6.7 H))^2) ds - d(ln ue)].
  const double s = 0.5 * (a.sqrt_ctau + b.sqrt_ctau), s_eq = 0.5 * (ca.sqrt_ctau_eq + cb.sqrt_ctau_eq);
  const double delta = 0.5 * (ca.delta_m + cb.delta_m);
  const double g = (h - 1.0) / (6.7 * h);
  r[2] = 2.0 * (x[2] - f.ln_s_a) - 5.6 * (s_eq - s) * ds / delta -
         8.0 / (3.0 * h * theta) * (cf2 - g * g) * ds + 2.0 * dlog_ue;
  return r;
}

void apply(LayerState& b, const Eigen::Vector3d& x, Mode mode) {
  b.theta_m = std::exp(x[0]);
  if (mode == Mode::kDirect) {
    b.h = x[1];
  } else {
    b.ue_mps = std::exp(x[1]);
  }
  if (b.regime == Regime::kTurbulent) b.sqrt_ctau = std::exp(x[2]);
}

// The Newton step for the first n unknowns (n = 2 laminar, 3 turbulent), fixed-size.
Eigen::Vector3d newton_step(const Eigen::Matrix3d& j, const Eigen::Vector3d& r, int n) {
  Eigen::Vector3d dx = Eigen::Vector3d::Zero();
  if (n == 2) {
    dx.head<2>() = j.topLeftCorner<2, 2>().partialPivLu().solve(-r.head<2>());
  } else {
    dx = j.partialPivLu().solve(-r);
  }
  return dx;
}

std::optional<LayerState> solve(const LayerState& a, LayerState b, Mode mode, double nu,
                                const LayerState* guess) {
  const int n = b.regime == Regime::kLaminar ? 2 : 3;
  // a's closure in b's regime (at a transition point a is laminar, b turbulent).
  LayerState a_in_regime = a;
  a_in_regime.regime = b.regime;
  const Closure ca = closure_of(a_in_regime, nu);
  const Fixed f{a,
                ca,
                mode,
                nu,
                std::log(a.theta_m),
                std::log(a.ue_mps),
                std::log(ca.h_star),
                n == 3 ? std::log(a.sqrt_ctau) : 0.0,
                mode == Mode::kDirect ? std::log(b.ue_mps) : 0.0};
  Eigen::Vector3d x(f.ln_theta_a, mode == Mode::kDirect ? a.h : std::log(b.ue_mps),
                    std::log(std::max(a.sqrt_ctau, 1e-6)));
  if (guess) {  // the caller's predictor (the march's extrapolation, a neighbouring solution)
    x[0] = std::log(guess->theta_m);
    if (mode == Mode::kDirect) x[1] = std::max(guess->h, 1.05);
    if (mode == Mode::kInverse) x[1] = std::log(guess->ue_mps);
    if (n == 3) x[2] = std::log(std::max(guess->sqrt_ctau, 1e-6));
  } else {
    // Initial guess: theta grows like a flat-plate layer across the interval.
    x[0] += 0.5 * std::log1p((b.s_m - a.s_m) / std::max(a.s_m, b.s_m - a.s_m));
  }
  // Newton steps limited per unknown: the closures are strongly non-linear near H = 4.
  const Eigen::Vector3d max_step(0.5, mode == Mode::kDirect ? 0.3 : 0.2, 0.5);
  // The Jacobian (finite differences) is kept while the residual falls at least fourfold
  // per step (the chord method: from a good start each further step costs one residual
  // instead of n + 1) and recomputed where it does not. The converged solution is the
  // same: only the residual decides convergence.
  Eigen::Matrix3d j = Eigen::Matrix3d::Identity();
  bool have_j = false;
  double last_norm = std::numeric_limits<double>::infinity();
  for (int it = 0; it < 40; ++it) {
    apply(b, x, mode);
    const Eigen::Vector3d r = residuals(f, b, x);
    if (!r.allFinite()) return std::nullopt;
    const double norm = r.head(n).lpNorm<Eigen::Infinity>();
    // Converged: the residuals are changes of logarithms per sub-step, so 1e-9 is a relative
    // error of theta, H* or ue of 1e-9 per sub-step, 1e-7 over a march of a hundred (1e-11
    // before: one Newton iteration more per sub-step for a friction equal to 4e-8).
    if (norm < 1e-9) return b;
    if (!have_j || norm > 0.25 * last_norm) {
      for (int k = 0; k < n; ++k) {
        Eigen::Vector3d xp = x;
        const double eps = 1e-7 * std::max(1.0, std::abs(x[k]));
        xp[k] += eps;
        LayerState bp = b;
        apply(bp, xp, mode);
        j.col(k) = (residuals(f, bp, xp) - r) / eps;
      }
      have_j = true;
    }
    last_norm = norm;
    const Eigen::Vector3d dx = newton_step(j, r, n);
    if (!dx.allFinite()) return std::nullopt;
    double scale = 1.0;
    for (int k = 0; k < n; ++k) scale = std::min(scale, max_step[k] / std::max(std::abs(dx[k]), 1e-300));
    x += scale * dx;
    // H of a real profile stays above 1 (the closures are singular at H = 1).
    if (mode == Mode::kDirect) x[1] = std::max(x[1], 1.05);
  }
  return std::nullopt;
}

}  // namespace

double skin_friction(const LayerState& x, double nu_m2s) {
  return closure_of(x, nu_m2s).cf;
}

std::optional<LayerState> step_direct(const LayerState& a, double s2_m, double ue2_mps, double nu_m2s,
                                      const LayerState* guess) {
  LayerState b = a;
  b.s_m = s2_m;
  b.ue_mps = ue2_mps;
  return solve(a, b, Mode::kDirect, nu_m2s, guess);
}

std::optional<LayerState> step_inverse(const LayerState& a, double s2_m, double h2, double nu_m2s,
                                       const LayerState* guess) {
  LayerState b = a;
  b.s_m = s2_m;
  b.h = h2;
  return solve(a, b, Mode::kInverse, nu_m2s, guess);
}

double advance_amplification(const LayerState& a, const LayerState& b, double nu_m2s) {
  const double ra = amplification_rate_per_m(a.h, a.ue_mps * a.theta_m / nu_m2s, a.theta_m);
  const double rb = amplification_rate_per_m(b.h, b.ue_mps * b.theta_m / nu_m2s, b.theta_m);
  return a.n_amp + 0.5 * (ra + rb) * (b.s_m - a.s_m);
}

}  // namespace telltale::boundary_layer
