// SPDX-License-Identifier: GPL-3.0-or-later
#include "boundary_layer/step.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "boundary_layer/closures.h"
#include "boundary_layer/detail/closure_fits.h"

namespace telltale::boundary_layer {
namespace {

Closure closure_of(const LayerState& x, double nu) {
  const double re_theta = x.ue_mps * x.theta_m / nu;
  return x.regime == Regime::kLaminar ? laminar_closure(x.h, re_theta)
                                      : turbulent_closure(x.h, re_theta, x.theta_m, x.sqrt_ctau);
}

bool cache_matches(const LayerState& x, double nu) {
  const LayerState::Cache& c = x.cache;
  return c.h == x.h && c.theta_m == x.theta_m && c.ue_mps == x.ue_mps && c.sqrt_ctau == x.sqrt_ctau &&
         c.regime == x.regime && c.nu_m2s == nu;
}

void set_cache_key(LayerState& x, double nu) {
  LayerState::Cache& c = x.cache;
  c.h = x.h;
  c.theta_m = x.theta_m;
  c.ue_mps = x.ue_mps;
  c.sqrt_ctau = x.sqrt_ctau;
  c.regime = x.regime;
  c.nu_m2s = nu;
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
  double ln_nu;
  // A laminar inverse solve: b's H is prescribed, so the laminar fits' functions of H and
  // ln H* of b are formed once for every iteration (the same operations on the same H).
  bool fixed_laminar_shape = false;
  detail::LaminarShapeT<double> shape_b{};
  double ln_h_star_b = 0.0;
};

// ln nu, kept per thread for the last nu asked (the solves of one march share one nu).
double ln_nu_of(double nu) {
  thread_local double last_nu = 0.0, last_ln = 0.0;
  if (nu != last_nu) {
    last_ln = std::log(nu);
    last_nu = nu;
  }
  return last_ln;
}

// b's closure in its regime, for a scalar T (double, or detail::Dual for the Jacobian).
// ln_re_theta: ln theta + ln ue - ln nu from the unknowns (turbulent only; no log).
template <class T>
detail::ClosureT<T> closure_t(Regime regime, const T& h, const T& ue, const T& theta, const T& sqrt_ctau,
                              double nu, const T& ln_re_theta) {
  const T re_theta = ue * theta / nu;
  return regime == Regime::kLaminar
             ? detail::laminar_closure_t(h, re_theta)
             : detail::turbulent_closure_ln_t(h, re_theta, ln_re_theta, theta, sqrt_ctau);
}

// b's closure and ln H* as the last residual evaluation left them (values only).
struct BValues {
  detail::ClosureT<double> c{};
  double ln_h_star = 0.0;
};

// b's state as the residuals see it: the unknowns x and theta, H, ue, sqrt_ctau of b.
template <class T>
struct BState {
  T x[3];
  T theta, h, ue, s;
};

// Residuals of the interval a -> b; closures averaged over the two ends (trapezoidal).
// One definition for the values (T = double) and their Jacobian (T = detail::Dual).
template <class T>
[[gnu::always_inline]] inline std::array<T, 3> residuals_t(const Fixed& f, const LayerState& b,
                                                           const BState<T>& y, BValues& out) {
  using std::log;
  const LayerState& a = f.a;
  const Closure& ca = f.ca;
  const T ln_ue_b = f.mode == Mode::kDirect ? T(f.ln_ue_b) : y.x[1];
  const detail::ClosureT<T> cb =
      f.fixed_laminar_shape ? detail::laminar_closure_of_shape_t(f.shape_b, y.ue * y.theta / f.nu)
                            : closure_t(b.regime, y.h, y.ue, y.theta, y.s, f.nu, y.x[0] + ln_ue_b - f.ln_nu);
  const T ln_h_star_b = f.fixed_laminar_shape ? T(f.ln_h_star_b) : log(cb.h_star);
  out.c = {detail::value(cb.h_star), detail::value(cb.cf), detail::value(cb.cd),
           detail::value(cb.sqrt_ctau_eq), detail::value(cb.delta_m)};
  out.ln_h_star = detail::value(ln_h_star_b);
  const double ds = b.s_m - a.s_m;
  const T theta = 0.5 * (a.theta_m + y.theta), h = 0.5 * (a.h + y.h);
  const T cf2 = 0.25 * (ca.cf + cb.cf);
  const T dlog_ue = f.mode == Mode::kDirect ? T(f.ln_ue_b - f.ln_ue_a) : y.x[1] - f.ln_ue_a;
  std::array<T, 3> r;
  // Momentum integral: d(ln theta) + (H + 2) d(ln ue) = Cf/2 ds / theta.
  r[0] = (y.x[0] - f.ln_theta_a) + (h + 2.0) * dlog_ue - cf2 * ds / theta;
  // Kinetic-energy shape equation: d(ln H*) + (1 - H) d(ln ue) = (2 CD / H* - Cf/2) ds / theta.
  const T src = 0.5 * (ca.cd / ca.h_star + cb.cd / cb.h_star) * 2.0 - cf2;
  r[1] = (ln_h_star_b - f.ln_h_star_a) + (1.0 - h) * dlog_ue - src * ds / theta;
  if (b.regime == Regime::kLaminar) {
    r[2] = T(0.0);
    return r;
  }
  // Lag equation (Drela 1989): 2 d(ln S) = 5.6 (S_eq - S) ds / delta
  //   + 2 [4 / (3 delta*) (Cf/2 - ((H - 1) / (6.7 H))^2) ds - d(ln ue)].
  const T s = 0.5 * (a.sqrt_ctau + y.s), s_eq = 0.5 * (ca.sqrt_ctau_eq + cb.sqrt_ctau_eq);
  const T delta = 0.5 * (ca.delta_m + cb.delta_m);
  const T g = (h - 1.0) / (6.7 * h);
  r[2] = 2.0 * (y.x[2] - f.ln_s_a) - 5.6 * (s_eq - s) * ds / delta -
         8.0 / (3.0 * h * theta) * (cf2 - g * g) * ds + 2.0 * dlog_ue;
  return r;
}

// The residuals at b (whose state apply() set from x).
Eigen::Vector3d residuals(const Fixed& f, const LayerState& b, const Eigen::Vector3d& x, BValues& out) {
  const BState<double> y{{x[0], x[1], x[2]}, b.theta_m, b.h, b.ue_mps, b.sqrt_ctau};
  const std::array<double, 3> r = residuals_t(f, b, y, out);
  return {r[0], r[1], r[2]};
}

// The residuals and their exact Jacobian with respect to the first N unknowns at x (the
// same state as apply(b, x, mode)): one evaluation in dual numbers of N tangents (N = 2 for
// a laminar layer, which has no lag equation).
template <int N>
Eigen::Vector3d residuals_and_jacobian_n(const Fixed& f, const LayerState& b, const Eigen::Vector3d& x,
                                         Eigen::Matrix3d& j, BValues& out) {
  using D = detail::DualN<N>;
  BState<D> y;
  for (int k = 0; k < 3; ++k) y.x[k] = k < N ? D::variable(x[k], k) : D(x[k]);
  // exp of the unknowns: apply() has set b's fields to them (d exp(x) / dx = exp(x)).
  y.theta = detail::chain(b.theta_m, y.x[0], b.theta_m);
  y.h = f.mode == Mode::kDirect ? y.x[1] : D(b.h);
  y.ue = f.mode == Mode::kDirect ? D(b.ue_mps) : detail::chain(b.ue_mps, y.x[1], b.ue_mps);
  y.s = N == 3 ? detail::chain(b.sqrt_ctau, y.x[2], b.sqrt_ctau) : D(b.sqrt_ctau);
  const std::array<D, 3> r = residuals_t(f, b, y, out);
  j = Eigen::Matrix3d::Identity();
  for (int row = 0; row < N; ++row)
    for (int k = 0; k < N; ++k) j(row, k) = r[static_cast<std::size_t>(row)].d[k];
  return {r[0].v, r[1].v, r[2].v};
}

Eigen::Vector3d residuals_and_jacobian(const Fixed& f, const LayerState& b, const Eigen::Vector3d& x, int n,
                                       Eigen::Matrix3d& j, BValues& out) {
  return n == 2 ? residuals_and_jacobian_n<2>(f, b, x, j, out) : residuals_and_jacobian_n<3>(f, b, x, j, out);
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

// The inverse of the Jacobian's first n rows and columns (n = 2 laminar, 3 turbulent; the
// rest zero), by cofactors (Eigen's fixed-size inverse): formed once per Jacobian, so that a
// chord step that keeps the Jacobian costs one 3 x 3 product instead of a factorisation.
Eigen::Matrix3d inverse_of(const Eigen::Matrix3d& j, int n) {
  Eigen::Matrix3d inv = Eigen::Matrix3d::Zero();
  if (n == 2) {
    inv.topLeftCorner<2, 2>() = j.topLeftCorner<2, 2>().inverse();
  } else {
    inv = j.inverse();
  }
  return inv;
}

std::optional<LayerState> solve(const LayerState& a, LayerState b, Mode mode, double nu,
                                const LayerState* guess) {
  const int n = b.regime == Regime::kLaminar ? 2 : 3;
  // a's closure in b's regime and its logarithms (kept in a's cache where it has them).
  LayerState a_in_regime;
  const LayerState* start = &a;
  if (a.regime != b.regime || !a.cache.has_logs || !cache_matches(a, nu)) {
    a_in_regime = a;
    a_in_regime.regime = b.regime;
    a_in_regime = with_start_cache(a_in_regime, nu);
    start = &a_in_regime;
  }
  const LayerState::Cache& ac = start->cache;
  Fixed f{a,
          ac.closure,
          mode,
          nu,
          ac.ln_theta_m,
          ac.ln_ue_mps,
          ac.ln_h_star,
          n == 3 ? ac.ln_sqrt_ctau : 0.0,
          mode == Mode::kDirect ? std::log(b.ue_mps) : 0.0,
          n == 3 ? ln_nu_of(nu) : 0.0};
  if (mode == Mode::kInverse && n == 2) {
    f.fixed_laminar_shape = true;
    f.shape_b = detail::laminar_shape_t(b.h);
    f.ln_h_star_b = std::log(f.shape_b.h_star);
  }
  // x[2] of a laminar layer is never read (no lag equation; its Jacobian row and column
  // are zero), so it stays 0; the logarithms of the start are taken only where no guess
  // replaces them.
  Eigen::Vector3d x(f.ln_theta_a, 0.0, 0.0);
  if (guess) {  // the caller's predictor (the march's extrapolation, a neighbouring solution)
    // Its logarithms where it carries them (the march's predictor extrapolates in them).
    const bool logs = guess->cache.has_logs && cache_matches(*guess, nu);
    x[0] = logs ? guess->cache.ln_theta_m : std::log(guess->theta_m);
    if (mode == Mode::kDirect) x[1] = std::max(guess->h, 1.05);
    if (mode == Mode::kInverse) x[1] = logs ? guess->cache.ln_ue_mps : std::log(guess->ue_mps);
    if (n == 3)
      x[2] = logs && guess->sqrt_ctau >= 1e-6 ? guess->cache.ln_sqrt_ctau
                                              : std::log(std::max(guess->sqrt_ctau, 1e-6));
  } else {
    x[1] = mode == Mode::kDirect ? a.h : std::log(b.ue_mps);
    if (n == 3) x[2] = std::log(std::max(a.sqrt_ctau, 1e-6));
    // Initial guess: theta grows like a flat-plate layer across the interval.
    x[0] += 0.5 * std::log1p((b.s_m - a.s_m) / std::max(a.s_m, b.s_m - a.s_m));
  }
  // Newton steps limited per unknown: the closures are strongly non-linear near H = 4.
  const Eigen::Vector3d max_step(0.5, mode == Mode::kDirect ? 0.3 : 0.2, 0.5);
  // The Jacobian (exact, from one evaluation in dual numbers) is kept while the residual
  // falls at least fourfold per step (the chord method: from a good start each further step
  // costs one residual) and recomputed where it does not. The converged solution is the
  // same: only the residual decides convergence.
  Eigen::Matrix3d j = Eigen::Matrix3d::Identity(), j_inv = Eigen::Matrix3d::Identity();
  bool have_j = false;
  double last_norm = std::numeric_limits<double>::infinity();
  // A direct solve with no root (the prescribed deceleration beyond the singular point, H
  // near 4) ends in a limit cycle of the step limit: H alternates between two values a step
  // limit apart, bitwise the same every second iteration, and the residual stays where it is.
  // Four such periods in a row end the solve (none that converged had one on the examples:
  // the friction of every example and of the default sloop unchanged, docs/boundary-layer.md
  // "Cost"); before, it ran all 40 iterations, a Jacobian each.
  std::array<double, 2> h_before{-1.0, -1.0}, norm_before{0.0, 0.0};
  int cycling = 0;
  for (int it = 0; it < 40; ++it) {
    apply(b, x, mode);
    BValues vb;
    const Eigen::Vector3d r = have_j ? residuals(f, b, x, vb) : residuals_and_jacobian(f, b, x, n, j, vb);
    if (!r.allFinite()) return std::nullopt;
    const double norm = r.head(n).lpNorm<Eigen::Infinity>();
    // Converged: the residuals are changes of logarithms per sub-step, so 1e-9 is a relative
    // error of theta, H* or ue of 1e-9 per sub-step, 1e-7 over a march of a hundred (1e-11
    // before: one Newton iteration more per sub-step for a friction equal to 4e-8).
    if (norm < 1e-9) {
      b.cache = {};
      b.cache.has_closure = true;
      b.cache.closure = {vb.c.h_star, vb.c.cf, vb.c.cd, vb.c.sqrt_ctau_eq, vb.c.delta_m};
      b.cache.ln_h_star = vb.ln_h_star;
      // The logarithms of a sub-step starting here are the converged unknowns themselves
      // (b's fields are their exp; in direct mode ln ue is the one the residuals used):
      // equal to log(exp(x)) to round-off, three logs fewer per sub-step.
      b.cache.has_logs = true;
      b.cache.ln_theta_m = x[0];
      b.cache.ln_ue_mps = mode == Mode::kDirect ? f.ln_ue_b : x[1];
      b.cache.ln_sqrt_ctau = n == 3 ? x[2] : 0.0;
      set_cache_key(b, nu);
      return b;
    }
    if (mode == Mode::kDirect) {
      cycling = x[1] == h_before[1] && norm > 0.99 * norm_before[1] ? cycling + 1 : 0;
      if (cycling >= 8) return std::nullopt;
      h_before = {x[1], h_before[0]};
      norm_before = {norm, norm_before[0]};
    }
    if (have_j && norm > 0.25 * last_norm) residuals_and_jacobian(f, b, x, n, j, vb);
    if (!have_j || norm > 0.25 * last_norm) j_inv = inverse_of(j, n);
    have_j = true;
    last_norm = norm;
    const Eigen::Vector3d dx = -(j_inv * r);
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
  // The solve's own value while the state is the one it solved (bitwise the same number:
  // the residual's closure is this closure at this state).
  if (x.cache.has_closure && cache_matches(x, nu_m2s)) return x.cache.closure.cf;
  return closure_of(x, nu_m2s).cf;
}

bool cache_valid(const LayerState& x, double nu_m2s) {
  return cache_matches(x, nu_m2s);
}

bool has_start_cache(const LayerState& x, double nu_m2s) {
  return x.cache.has_closure && x.cache.has_logs && cache_matches(x, nu_m2s);
}

LayerState with_start_cache(const LayerState& x, double nu_m2s) {
  LayerState r = x;
  LayerState::Cache& c = r.cache;
  if (!c.has_closure || !cache_matches(r, nu_m2s)) {
    c = {};
    c.has_closure = true;
    c.closure = closure_of(r, nu_m2s);
    c.ln_h_star = std::log(c.closure.h_star);
    set_cache_key(r, nu_m2s);
  }
  if (!c.has_logs) {
    c.has_logs = true;
    c.ln_theta_m = std::log(r.theta_m);
    c.ln_ue_mps = std::log(r.ue_mps);
    c.ln_sqrt_ctau = r.regime == Regime::kTurbulent ? std::log(r.sqrt_ctau) : 0.0;
  }
  return r;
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

namespace {

// dN/ds at x: the kept value while x is the state it was computed for (one march, one nu).
double amplification_rate_of(const LayerState& x, double nu_m2s) {
  if (x.nr_h == x.h && x.nr_theta_m == x.theta_m && x.nr_ue_mps == x.ue_mps && std::isfinite(x.n_rate_per_m))
    return x.n_rate_per_m;
  return amplification_rate_per_m(x.h, x.ue_mps * x.theta_m / nu_m2s, x.theta_m);
}

}  // namespace

double advance_amplification(const LayerState& a, LayerState& b, double nu_m2s) {
  const double ra = amplification_rate_of(a, nu_m2s);
  const double rb = amplification_rate_per_m(b.h, b.ue_mps * b.theta_m / nu_m2s, b.theta_m);
  b.n_rate_per_m = rb;
  b.nr_h = b.h;
  b.nr_theta_m = b.theta_m;
  b.nr_ue_mps = b.ue_mps;
  return a.n_amp + 0.5 * (ra + rb) * (b.s_m - a.s_m);
}

}  // namespace telltale::boundary_layer
