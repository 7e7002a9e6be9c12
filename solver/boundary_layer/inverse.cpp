// SPDX-License-Identifier: GPL-3.0-or-later
// Direct / inverse choice of one sub-step (docs/theory.md §4: the march continues through
// separation instead of stopping at the Goldstein singularity).
//
// Direct mode prescribes U_e and solves for theta and H; it has no solution once the
// prescribed deceleration exceeds what the layer can sustain (H* reaches its minimum:
// H = 4 laminar, H0 = 3 + 400 / Re_theta turbulent). Inverse mode prescribes H and solves
// for U_e. Here H at the end of the sub-step is searched, within the growth allowed per
// momentum thickness, for the U_e closest to the prescribed one: where a root exists the
// layer follows the prescribed U_e exactly (attached, but beyond the direct limit); where
// none exists the layer has separated, and
//  - laminar: H grows at the allowed rate (the separated shear layer of a bubble, at
//    nearly constant pressure, until it transitions);
//  - turbulent behind a laminar separation (the reattaching part of a bubble): the lowest H
//    not above the upstream one that meets the prescribed U_e, else H falls at the allowed
//    rate to the direct limit (Drela's inverse march), where the direct march resumes;
//  - turbulent separation: H, at most H0, takes the value nearest the prescribed U_e (it
//    stays near H0, where the layer decelerates most, until the prescribed U_e lets it
//    reattach). Beyond H0 ue rises with H: that branch would run away from the prescribed
//    U_e, so it is used only behind a laminar separation.
#include <algorithm>
#include <array>
#include <cmath>
#include <span>

#include "boundary_layer/closures.h"
#include "boundary_layer/detail/march_impl.h"

namespace telltale::boundary_layer {
namespace {

constexpr int kSamples = 12;
constexpr double kLaminarSingularH = 4.0;  // minimum of the laminar H* (closures.cpp)

struct Sample {
  double h = 0.0, g = 0.0;  // g = ue(H) - ue_prescribed
  std::optional<LayerState> layer;
};

// guess: a neighbouring solution (another H of the same sub-step) where Newton starts.
Sample inverse_at(const LayerState& a, double s2, double h2, double ue2, double nu,
                  const std::optional<LayerState>& guess = std::nullopt) {
  Sample p;
  p.h = h2;
  p.layer = step_inverse(a, s2, h2, nu, guess ? &*guess : nullptr);
  if (p.layer) p.g = p.layer->ue_mps - ue2;
  return p;
}

// Regula falsi (Illinois variant) on a bracketing pair: g is smooth in H on one branch.
std::optional<LayerState> refine_root(const LayerState& a, double s2, double ue2, double nu, Sample lo,
                                      Sample hi) {
  int side = 0;
  for (int it = 0; it < 40 && std::abs(hi.h - lo.h) > 1e-7; ++it) {
    const double h = (lo.h * hi.g - hi.h * lo.g) / (hi.g - lo.g);
    Sample mid = inverse_at(a, s2, h, ue2, nu, std::abs(h - lo.h) < std::abs(h - hi.h) ? lo.layer : hi.layer);
    if (!mid.layer) return std::nullopt;
    if (std::abs(mid.g) < 1e-10 * ue2) return mid.layer;
    if ((mid.g > 0.0) == (lo.g > 0.0)) {
      lo = mid;
      if (side == -1) hi.g *= 0.5;  // Illinois: halve the stale end's weight
      side = -1;
    } else {
      hi = mid;
      if (side == 1) lo.g *= 0.5;
      side = 1;
    }
  }
  return std::abs(lo.g) < std::abs(hi.g) ? lo.layer : hi.layer;
}

// The bracketed root nearest to the upstream H (continuity of the solution branch), or the
// lowest one.
std::optional<LayerState> best_root(const LayerState& a, double s2, double ue2, double nu,
                                    std::span<const Sample> samples, bool lowest) {
  std::optional<LayerState> best;
  double best_dist = 1e300;
  for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
    const Sample &p = samples[k], &q = samples[k + 1];
    if (!p.layer || !q.layer || (p.g > 0.0) == (q.g > 0.0)) continue;
    const double dist = lowest ? p.h : std::min(std::abs(p.h - a.h), std::abs(q.h - a.h));
    if (dist >= best_dist) continue;
    if (auto r = refine_root(a, s2, ue2, nu, p, q)) {
      best = r;
      best_dist = dist;
    }
  }
  return best;
}

// The least |g| at an end of the sampled range (k = 0 or the last): one solve at tol inside
// that end says whether f = sign g still falls towards the end. Then no search is needed: a
// dip of f below zero between the end sample and its neighbour would need a second extremum
// of g within one sample spacing (g has one, at the singular point), or lie within tol of the
// end, below the resolution of the search itself (which stops at a bracket of a few tol). The
// difference must exceed the solves' own noise (the Newton tolerance, 1e-9 in ln ue) with a
// margin, else the search runs. A sign change at the probe is a root's sample. On the default
// sloop this skips half of the searches (a third of their solves) and changes no result: run
// anyway, none of the skipped searches found a root there, in the BL tests or in the examples
// test (docs/boundary-layer.md "Cost").
bool falls_to_end(const LayerState& a, double s2, double ue2, double nu, const Sample& end, double sign,
                  double step_in, Sample& extra) {
  const Sample p = inverse_at(a, s2, end.h + step_in, ue2, nu, end.layer);
  if (!p.layer) return false;
  if (sign * p.g < 0.0) {
    extra = p;
    return true;
  }
  return sign * (p.g - end.g) > 1e-8 * ue2;
}

// Near the singular point g(H) has an extremum and two close roots, which the samples can
// straddle: when no sample pair brackets a root, the extremum next to the sample of least
// |g| is searched (Brent's minimisation: golden sections with parabolic steps, each
// step one solve) and the first point where g changes sign becomes a sample (it lies
// between the two roots, which the neighbouring samples then bracket). No sign change
// down to the search's tolerance: no root there.
void add_extremum(const LayerState& a, double s2, double ue2, double nu,
                  std::array<Sample, kSamples>& samples, Sample& extra) {
  int k = -1;
  for (int i = 0; i < kSamples; ++i)
    if (samples[i].layer && (k < 0 || std::abs(samples[i].g) < std::abs(samples[k].g))) k = i;
  if (k < 0) return;
  const double sign = samples[k].g > 0.0 ? 1.0 : -1.0;  // minimise f = sign * g
  double lo = samples[std::max(k - 1, 0)].h, hi = samples[std::min(k + 1, kSamples - 1)].h;
  constexpr double kCGold = 0.3819660112501051;
  // The bracket shrinks to 2e-4 of its width (the golden-section search of 16 steps it
  // replaces ended at 5e-4); g is flat at its extremum, so f is known far better there.
  const double tol = 1e-4 * (hi - lo);
  if ((k == 0 || k == kSamples - 1) &&
      falls_to_end(a, s2, ue2, nu, samples[k], sign, k == 0 ? tol : -tol, extra))
    return;
  double x = samples[k].h, w = x, v = x;
  double fx = sign * samples[k].g, fw = fx, fv = fx;
  double d = 0.0, e = 0.0;
  for (int it = 0; it < 40; ++it) {
    const double xm = 0.5 * (lo + hi);
    if (std::abs(x - xm) <= 2.0 * tol - 0.5 * (hi - lo)) return;
    bool golden = true;
    if (std::abs(e) > tol) {  // parabola through x, w, v
      double r = (x - w) * (fx - fv), q = (x - v) * (fx - fw), p = (x - v) * q - (x - w) * r;
      q = 2.0 * (q - r);
      if (q > 0.0) p = -p;
      q = std::abs(q);
      const double e_prev = e;
      e = d;
      if (std::abs(p) < std::abs(0.5 * q * e_prev) && p > q * (lo - x) && p < q * (hi - x)) {
        d = p / q;
        golden = false;
        const double u = x + d;
        if (u - lo < 2.0 * tol || hi - u < 2.0 * tol) d = xm >= x ? tol : -tol;
      }
    }
    if (golden) {
      e = x >= xm ? lo - x : hi - x;
      d = kCGold * e;
    }
    const double u = std::abs(d) >= tol ? x + d : x + (d >= 0.0 ? tol : -tol);
    const Sample pu = inverse_at(a, s2, u, ue2, nu, samples[k].layer);
    if (!pu.layer) return;
    const double fu = sign * pu.g;
    if (fu < 0.0) {
      extra = pu;
      return;
    }
    if (fu <= fx) {
      (u >= x ? lo : hi) = x;
      v = w;
      fv = fw;
      w = x;
      fw = fx;
      x = u;
      fx = fu;
    } else {
      (u < x ? lo : hi) = u;
      if (fu <= fw || w == x) {
        v = w;
        fv = fw;
        w = u;
        fw = fu;
      } else if (fu <= fv || v == x || v == w) {
        v = u;
        fv = fu;
      }
    }
  }
}

// Root of g in [h_lo, h_hi] nearest to the upstream H (continuity of the solution branch),
// or the lowest one, on kSamples equally spaced values of H. The sample pairs are taken in
// the order of that preference and the samples solved only as a pair needs them, so that
// the first bracket that refines is the answer (usually next to the upstream H, after two
// or three samples); only when no pair brackets a root are all of them solved (for the
// extremum search and the caller's nearest()).
std::optional<LayerState> find_root(const LayerState& a, double s2, double ue2, double nu, double h_lo,
                                    double h_hi, std::array<Sample, kSamples>& samples, bool lowest,
                                    const LayerState* guess) {
  std::array<bool, kSamples> done{};
  const auto h_of = [&](int k) { return h_lo + (h_hi - h_lo) * k / (kSamples - 1); };
  const auto solve_sample = [&](int k) {
    if (done[k]) return;
    // Newton starts from the nearest solved sample (H changes little between them).
    std::optional<LayerState> start = guess ? std::optional<LayerState>(*guess) : std::nullopt;
    for (int d = 1; d < kSamples; ++d) {
      if (k - d >= 0 && done[k - d] && samples[k - d].layer) {
        start = samples[k - d].layer;
        break;
      }
      if (k + d < kSamples && done[k + d] && samples[k + d].layer) {
        start = samples[k + d].layer;
        break;
      }
    }
    samples[k] = inverse_at(a, s2, h_of(k), ue2, nu, start);
    done[k] = true;
  };
  std::array<int, kSamples - 1> order{};
  std::array<double, kSamples - 1> dist{};
  for (int k = 0; k + 1 < kSamples; ++k) {
    order[k] = k;
    dist[k] = lowest ? h_of(k) : std::min(std::abs(h_of(k) - a.h), std::abs(h_of(k + 1) - a.h));
  }
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return dist[x] < dist[y]; });
  for (const int k : order) {
    solve_sample(k);
    solve_sample(k + 1);
    const Sample &p = samples[k], &q = samples[k + 1];
    if (!p.layer || !q.layer || (p.g > 0.0) == (q.g > 0.0)) continue;
    if (auto r = refine_root(a, s2, ue2, nu, p, q)) return r;
  }
  bool bracket = false;
  for (int k = 0; k + 1 < kSamples; ++k)
    bracket |= samples[k].layer && samples[k + 1].layer && (samples[k].g > 0.0) != (samples[k + 1].g > 0.0);
  if (bracket) return std::nullopt;  // bracketed, but no bracket refined
  Sample extra;
  add_extremum(a, s2, ue2, nu, samples, extra);
  if (!extra.layer) return std::nullopt;
  // Insert it in H order (replacing nothing: the last sample is kept apart).
  std::array<Sample, kSamples + 1> all;
  int j = 0;
  bool placed = false;
  for (int k = 0; k < kSamples; ++k) {
    if (!placed && extra.h < samples[k].h) {
      all[j++] = extra;
      placed = true;
    }
    all[j++] = samples[k];
  }
  if (!placed) all[j++] = extra;
  return best_root(a, s2, ue2, nu, std::span<const Sample>(all), lowest);
}

// The sample whose U_e comes nearest the prescribed one.
const Sample* nearest(const std::array<Sample, kSamples>& samples) {
  const Sample* best = nullptr;
  for (const Sample& p : samples)
    if (p.layer && (!best || std::abs(p.g) < std::abs(best->g))) best = &p;
  return best;
}

}  // namespace

Solved solve_substep(const LayerState& a_in, double s2, double ue_direct, double ue2, const Options& o,
                     bool reattaching, const LayerState* guess) {
  const double nu = o.nu_m2s;
  // a's closure and logarithms once for every solve of this sub-step (the inverse search
  // solves up to a few tens from it).
  // (The march's start states have them already: then a is a_in, not a copy.)
  LayerState a_cached;
  const bool ready = has_start_cache(a_in, nu);
  if (!ready) a_cached = with_start_cache(a_in, nu);
  const LayerState& a = ready ? a_in : a_cached;
  const bool laminar = a.regime == Regime::kLaminar;
  const double direct_max = laminar ? o.laminar_direct_max_h : o.turbulent_direct_max_h;
  if (a.h <= direct_max + 0.2) {
    if (auto d = step_direct(a, s2, ue_direct, nu, guess); d && d->h <= direct_max)
      return {*d, false, skin_friction(*d, nu) <= 0.0, true};
  }
  const double rate = laminar ? o.laminar_inverse_dh_per_theta : o.turbulent_inverse_dh_per_theta;
  const double dh = rate * (s2 - a.s_m) / a.theta_m;
  const double h_lo = std::max(1.1, a.h - dh);
  const double h_hi = std::min(o.max_h, a.h + dh);
  // The singular point of the direct problem bounds the attached branch.
  const double h_singular = laminar ? kLaminarSingularH : turbulent_h0(a.ue_mps * a.theta_m / nu);
  std::array<Sample, kSamples> samples;
  if (reattaching && !laminar) {
    // Behind a bubble's transition: the lowest H (at most the upstream one) that meets the
    // prescribed U_e, else H falls at the allowed rate to the direct limit (Drela's
    // inverse march), where the direct march takes over again.
    const double hi = std::max(h_lo + 1e-3, std::min(a.h, o.max_h));
    if (auto r = find_root(a, s2, ue2, nu, h_lo, hi, samples, /*lowest=*/true, guess))
      return {*r, true, r->h > h_singular || skin_friction(*r, nu) <= 0.0, true};
    const double h2 = std::max(h_lo, direct_max);
    if (auto r = step_inverse(a, s2, h2, nu)) return {*r, true, h2 > direct_max, true};
  }
  const double root_hi = std::min(h_hi, h_singular);
  if (root_hi > h_lo) {
    if (auto r = find_root(a, s2, ue2, nu, h_lo, root_hi, samples, /*lowest=*/false, guess))
      return {*r, true, skin_friction(*r, nu) <= 0.0, true};
  }
  if (laminar) {
    if (auto r = step_inverse(a, s2, h_hi, nu)) return {*r, true, true, true};
  } else if (root_hi > h_lo) {
    if (const Sample* best = nearest(samples)) return {*best->layer, true, true, true};
  } else if (auto r = step_inverse(a, s2, std::max(h_lo, std::min(a.h, h_singular)), nu)) {
    return {*r, true, true, true};
  }
  // No converged solution at all: carry the layer over unchanged (reported, never NaN).
  LayerState carried = a;
  carried.s_m = s2;
  carried.ue_mps = ue_direct;
  return {carried, true, true, false};
}

}  // namespace telltale::boundary_layer
