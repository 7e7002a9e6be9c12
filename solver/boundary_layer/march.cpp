// SPDX-License-Identifier: GPL-3.0-or-later
// The march along one streamline (docs/theory.md §4): start, sub-steps, transition and the
// flow-state bookkeeping (laminar, bubble, turbulent, separated).
#include "boundary_layer/march.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "boundary_layer/closures.h"
#include "boundary_layer/detail/march_impl.h"
#include "boundary_layer/start.h"

namespace telltale::boundary_layer {
namespace {

class Marcher {
 public:
  Marcher(std::span<const double> s, std::span<const double> ue, const Options& o) : s_(s), ue_(ue), o_(o) {}

  Result run() {
    start();
    for (std::size_t i = 1; i + 1 < s_.size(); ++i) {
      interval(s_[i + 1]);
      record(i + 1);
    }
    finish();
    return std::move(r_);
  }

 private:
  // The interval of the last call is tried first (the sub-steps walk the stations in order):
  // where s lies in it, it is the one the binary search would find.
  double ue_at(double s) const {
    std::size_t j = j_hint_;
    if (!(s_[j - 1] <= s && s < s_[j])) {
      const auto it = std::upper_bound(s_.begin(), s_.end(), s);
      j = std::clamp<std::size_t>(it - s_.begin(), 1, s_.size() - 1);
      j_hint_ = j;
    }
    const double t = (s - s_[j - 1]) / (s_[j] - s_[j - 1]);
    return ue_[j - 1] + t * (ue_[j] - ue_[j - 1]);
  }
  double re_theta(const LayerState& x) const { return x.ue_mps * x.theta_m / o_.nu_m2s; }

  // First interval: the method's own similar solution (start.h) with the local exponent
  // m = x ue' / ue (1 at a stagnation point, ~0 behind a sharp edge).
  void start() {
    const double x1 = s_[1] - s_[0];
    const bool stagnation = ue_[0] <= 1e-9 * ue_[1];
    const SimilarStart sim = similar_start(stagnation ? 1.0 : (ue_[1] - ue_[0]) / ue_[1]);
    x_.s_m = s_[1];
    x_.ue_mps = ue_[1];
    x_.h = sim.h;
    x_.theta_m = std::sqrt(sim.q * o_.nu_m2s * x1 / ue_[1]);
    x_.n_amp = 0.5 * x1 * amplification_rate_per_m(x_.h, re_theta(x_), x_.theta_m);
    if (o_.forced_transition_s_m && *o_.forced_transition_s_m <= s_[1]) become_turbulent(true);
    r_.stations.resize(s_.size());
    record(1);
    Station& s0 = r_.stations[0];
    s0 = r_.stations[1];
    s0.s_m = s_[0];
    s0.ue_mps = s0.ue_bl_mps = ue_[0];
    // Similar layer: theta ~ sqrt(x / ue); finite at a stagnation point (ue ~ x), zero at
    // a sharp edge.
    s0.theta_m = stagnation ? x_.theta_m : 0.0;
    s0.delta_star_m = s0.theta_m * s0.h;
    s0.re_theta = ue_[0] * s0.theta_m / o_.nu_m2s;
    s0.n_amp = 0.0;
  }

  void become_turbulent(bool forced) {
    r_.transition_s_m = x_.s_m;
    r_.transition_forced = forced;
    x_.regime = Regime::kTurbulent;
    // Free transition: Drela's initial shear stress (below equilibrium, closures.h). A trip
    // makes the layer turbulent at once: the equilibrium stress of the local profile.
    x_.sqrt_ctau = forced ? turbulent_closure(x_.h, re_theta(x_), x_.theta_m, 0.0).sqrt_ctau_eq
                          : transition_sqrt_ctau(x_.h, re_theta(x_), x_.theta_m);
  }

  // Sub-steps: at most max_substep_theta momentum thicknesses long, and at most a 5 %
  // change of ue each (the trapezoidal rule in ln ue; near a stagnation point ue doubles
  // between the first stations).
  void interval(double s_end) {
    const double ds = s_end - x_.s_m;
    const double by_theta = ds / (o_.max_substep_theta * x_.theta_m);
    const double by_ue = std::abs(std::log(ue_at(s_end) / x_.ue_mps)) / 0.05;
    const int n = std::clamp(static_cast<int>(std::ceil(std::max(by_theta, by_ue))), 1, 4000);
    const double s_start = x_.s_m;
    for (int k = 1; k <= n; ++k) substep(k == n ? s_end : s_start + ds * k / n);
  }

  // Arc length of free or forced transition inside (a, b], if any.
  std::optional<std::pair<double, bool>> transition_in(const LayerState& a, const LayerState& b) const {
    std::optional<std::pair<double, bool>> t;
    const auto lerp = [&](double fa, double fb) {
      return a.s_m + (b.s_m - a.s_m) * std::clamp(-fa / (fb - fa), 0.0, 1.0);
    };
    if (o_.transition == TransitionModel::kEnvelopeEN && b.n_amp >= o_.n_crit)
      t = {lerp(a.n_amp - o_.n_crit, b.n_amp - o_.n_crit), false};
    if (o_.transition == TransitionModel::kMichel) {
      const auto excess = [&](const LayerState& x) {
        return re_theta(x) - michel_re_theta(x.ue_mps * (x.s_m - s_[0]) / o_.nu_m2s);
      };
      if (excess(b) >= 0.0) t = {lerp(excess(a), excess(b)), false};
    }
    const auto& f = o_.forced_transition_s_m;
    if (f && *f > a.s_m && *f <= b.s_m && (!t || *f < t->first)) t = {*f, true};
    return t;
  }

  // The edge velocity of a direct sub-step. Behind a stretch solved in inverse mode the
  // layer's edge velocity differs from the prescribed one; the difference is relaxed over
  // the length of that stretch (the distance over which a displacement bump of that length
  // perturbs the outer flow, thin-aerofoil theory) instead of being imposed as a jump,
  // which would throw the turbulent closures far outside their range. The inverse search
  // always aims at the prescribed U_e.
  // ue_s: ue_at(s), which the caller also passes on as the prescribed value.
  double target_ue(double s, double ue_s) const {
    // No mismatch (no inverse stretch yet, or one that met U_e): the factor is exactly 1.
    if (mismatch_ == 0.0) return ue_s;
    const double relax = mismatch_ * std::exp(-(s - release_s_) / relax_length_);
    return ue_s * (1.0 + relax);
  }
  Solved solve_to(const LayerState& a, double s, bool reattaching, const LayerState* guess = nullptr) const {
    const double ue_s = ue_at(s);
    return solve_substep(a, s, target_ue(s, ue_s), ue_s, o_, reattaching, guess);
  }
  void note_mode(const Solved& b) {
    if (b.inverse) {
      if (!last_.inverse) inverse_start_s_ = x_.s_m;
      mismatch_ = b.layer.ue_mps / ue_at(b.layer.s_m) - 1.0;
      release_s_ = b.layer.s_m;
      relax_length_ = std::max(b.layer.s_m - inverse_start_s_, 10.0 * b.layer.theta_m);
    }
  }

  // Where Newton starts for the sub-step to sb: the last two states of this regime
  // extrapolated linearly in s (ln theta, H, ln ue, ln sqrt_ctau). Only the start moves:
  // the solution is the one the residuals fix. The logarithms are the states' own (their
  // caches: no log here), and the guess carries the extrapolated ones to the solve.
  std::optional<LayerState> predict(double sb) const {
    if (!have_prev_ || prev_.regime != x_.regime || !(x_.s_m > prev_.s_m) || prev_.theta_m <= 0.0)
      return std::nullopt;
    const double nu = o_.nu_m2s;
    const LayerState& x = x_;  // with its logarithms (substep)
    const LayerState p = prev_.cache.has_logs && cache_valid(prev_, nu) ? prev_ : with_start_cache(prev_, nu);
    const double t = std::min((sb - x.s_m) / (x.s_m - p.s_m), 2.0);
    const auto ext = [t](double now, double before) { return now + t * (now - before); };
    LayerState g = x;
    g.s_m = sb;
    g.cache.has_closure = false;
    g.cache.ln_theta_m = ext(x.cache.ln_theta_m, p.cache.ln_theta_m);
    g.cache.ln_ue_mps = ext(x.cache.ln_ue_mps, p.cache.ln_ue_mps);
    g.theta_m = std::exp(g.cache.ln_theta_m);
    g.h = ext(x.h, p.h);
    g.ue_mps = std::exp(g.cache.ln_ue_mps);
    if (x.regime == Regime::kTurbulent && p.sqrt_ctau > 0.0) {
      g.cache.ln_sqrt_ctau = ext(x.cache.ln_sqrt_ctau, p.cache.ln_sqrt_ctau);
      g.sqrt_ctau = std::exp(g.cache.ln_sqrt_ctau);
    }
    if (!std::isfinite(g.theta_m) || !std::isfinite(g.h) || !std::isfinite(g.ue_mps) ||
        !std::isfinite(g.sqrt_ctau))
      return std::nullopt;
    g.cache.h = g.h;
    g.cache.theta_m = g.theta_m;
    g.cache.ue_mps = g.ue_mps;
    g.cache.sqrt_ctau = g.sqrt_ctau;
    return g;
  }
  void advance_to(const LayerState& b) {
    prev_ = x_;
    have_prev_ = true;
    x_ = b;
  }

  void substep(double sb) {
    // Its closure and logarithms (the solves, predict), where it does not have them yet.
    if (!has_start_cache(x_, o_.nu_m2s)) x_ = with_start_cache(x_, o_.nu_m2s);
    const LayerState& a = x_;  // until advance_to()
    const std::optional<LayerState> guess = predict(sb);
    Solved b = solve_to(a, sb, in_bubble_, guess ? &*guess : nullptr);
    if (a.regime == Regime::kLaminar) {
      b.layer.n_amp = advance_amplification(a, b.layer, o_.nu_m2s);
      if (const auto t = transition_in(a, b.layer)) {
        if (t->first > a.s_m + 1e-9 * (sb - a.s_m)) {
          Solved lam = solve_to(a, t->first, false);
          lam.layer.n_amp = advance_amplification(a, lam.layer, o_.nu_m2s);
          track(a, lam);
          advance_to(lam.layer);
        }
        become_turbulent(t->second);
        const LayerState tr = x_;
        b = sb > tr.s_m ? solve_to(tr, sb, in_bubble_) : Solved{tr, false, false, true};
        track(tr, b);
        advance_to(b.layer);
        return;
      }
    }
    track(a, b);
    advance_to(b.layer);
  }

  // Separation / reattachment bookkeeping of one sub-step a -> b.
  void track(const LayerState& a, const Solved& b) {
    if (!b.converged) ++r_.unconverged_substeps;
    note_mode(b);
    last_ = b;
    const double cf_a = skin_friction(a, o_.nu_m2s), cf_b = skin_friction(b.layer, o_.nu_m2s);
    const double s_cf0 =
        cf_a > 0.0 && cf_b <= 0.0 ? a.s_m + (b.layer.s_m - a.s_m) * cf_a / (cf_a - cf_b) : b.layer.s_m;
    if (b.layer.regime == Regime::kLaminar) {
      if (b.separated) in_bubble_ = true;
      if (in_bubble_ && !b.separated) {  // laminar reattachment (a short bubble at low Re)
        in_bubble_ = false;
        if (!r_.reattachment_s_m) r_.reattachment_s_m = b.layer.s_m;
      }
      if (!r_.laminar_separation_s_m && cf_b <= 0.0) r_.laminar_separation_s_m = s_cf0;
      if (!first_singular_ && b.separated) first_singular_ = b.layer.s_m;
      return;
    }
    if (!r_.laminar_separation_s_m && first_singular_) r_.laminar_separation_s_m = first_singular_;
    if (in_bubble_ && !b.separated) {
      in_bubble_ = false;
      if (!r_.reattachment_s_m) r_.reattachment_s_m = b.layer.s_m;
    }
    if (!in_bubble_ && b.separated && !r_.turbulent_separation_s_m) r_.turbulent_separation_s_m = s_cf0;
  }

  FlowState state_now() const {
    if (x_.regime == Regime::kLaminar) return last_.separated ? FlowState::kBubble : FlowState::kLaminar;
    if (in_bubble_) return FlowState::kBubble;
    return last_.separated ? FlowState::kSeparated : FlowState::kTurbulent;
  }

  void record(std::size_t i) {
    // The closure of the regime (the solve's own while x_ is the state it solved).
    const double cf = skin_friction(x_, o_.nu_m2s);
    r_.stations[i] = {s_[i], ue_[i],       x_.ue_mps, x_.theta_m,   x_.theta_m * x_.h, x_.h,
                      cf,    re_theta(x_), x_.n_amp,  x_.sqrt_ctau, state_now(),       last_.inverse};
  }

  void finish() {
    if (in_bubble_) {  // never reattached: total separation (paper, "Boundary layer Analysis")
      r_.bubble_burst = true;
      for (Station& st : r_.stations)
        if (st.state == FlowState::kBubble) st.state = FlowState::kSeparated;
    }
    if (!r_.laminar_separation_s_m && first_singular_) r_.laminar_separation_s_m = first_singular_;
    std::ostringstream os;
    if (r_.unconverged_substeps > 0) {
      r_.termination = Termination::kDegraded;
      os << r_.unconverged_substeps << " sub-steps did not converge and carried the layer over; ";
    }
    os << "transition " << (r_.transition_s_m ? std::to_string(*r_.transition_s_m) + " m" : "none");
    if (r_.laminar_separation_s_m) os << ", laminar separation " << *r_.laminar_separation_s_m << " m";
    if (r_.reattachment_s_m) os << ", reattachment " << *r_.reattachment_s_m << " m";
    if (r_.bubble_burst) os << ", bubble burst (no reattachment)";
    if (r_.turbulent_separation_s_m) os << ", turbulent separation " << *r_.turbulent_separation_s_m << " m";
    r_.message = os.str();
  }

  std::span<const double> s_, ue_;
  mutable std::size_t j_hint_ = 1;  // ue_at's last interval (s_[j - 1], s_[j])
  const Options& o_;
  Result r_;
  LayerState x_;
  LayerState prev_;  // the state before x_ (predict)
  bool have_prev_ = false;
  Solved last_;
  bool in_bubble_ = false;
  std::optional<double> first_singular_;
  // Edge-velocity mismatch left by the last inverse stretch (target_ue).
  double mismatch_ = 0.0, release_s_ = 0.0, relax_length_ = 1.0, inverse_start_s_ = 0.0;
};

}  // namespace

Result march(std::span<const double> s_m, std::span<const double> ue_mps, const Options& options) {
  validate_input(s_m, ue_mps, options);
  return Marcher(s_m, ue_mps, options).run();
}

}  // namespace telltale::boundary_layer
