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
//    that meets the prescribed U_e, else H falls at the allowed rate to the direct limit,
//    where the direct march takes over again, as in Drela's inverse march (a standalone
//    march has no interaction law to do better);
//  - turbulent separation: H, at most H0, takes the value nearest the prescribed U_e (it
//    stays near H0, where the layer decelerates most, until the prescribed U_e lets it
//    reattach). Beyond H0 ue rises with H: that branch would run away from the prescribed
//    U_e, so it is used only behind a laminar separation.
#include <algorithm>
#include <array>
#include <cmath>

#include "boundary_layer/closures.h"
#include "boundary_layer/march_impl.h"

namespace telltale::boundary_layer {
namespace {

constexpr int kSamples = 12;
constexpr double kLaminarSingularH = 4.0;  // minimum of the laminar H* (closures.cpp)

struct Sample {
  double h = 0.0, g = 0.0;  // g = ue(H) - ue_prescribed
  std::optional<LayerState> layer;
};

Sample inverse_at(const LayerState& a, double s2, double h2, double ue2, double nu) {
  Sample p;
  p.h = h2;
  p.layer = step_inverse(a, s2, h2, nu);
  if (p.layer) p.g = p.layer->ue_mps - ue2;
  return p;
}

// Bisection on a bracketing pair (the residual g is smooth in H on one branch).
std::optional<LayerState> refine_root(const LayerState& a, double s2, double ue2, double nu, Sample lo,
                                      Sample hi) {
  for (int it = 0; it < 40 && std::abs(hi.h - lo.h) > 1e-7; ++it) {
    Sample mid = inverse_at(a, s2, 0.5 * (lo.h + hi.h), ue2, nu);
    if (!mid.layer) return std::nullopt;
    if ((mid.g > 0.0) == (lo.g > 0.0)) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return std::abs(lo.g) < std::abs(hi.g) ? lo.layer : hi.layer;
}

// Root of g in [h_lo, h_hi] nearest to the upstream H (continuity of the solution branch),
// or the lowest one.
std::optional<LayerState> find_root(const LayerState& a, double s2, double ue2, double nu, double h_lo,
                                    double h_hi, std::array<Sample, kSamples>& samples, bool lowest) {
  for (int k = 0; k < kSamples; ++k)
    samples[k] = inverse_at(a, s2, h_lo + (h_hi - h_lo) * k / (kSamples - 1), ue2, nu);
  std::optional<LayerState> best;
  double best_dist = 1e300;
  for (int k = 0; k + 1 < kSamples; ++k) {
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

}  // namespace

Solved solve_substep(const LayerState& a, double s2, double ue2, const Options& o, bool reattaching) {
  const double nu = o.nu_m2s;
  const bool laminar = a.regime == Regime::kLaminar;
  const double direct_max = laminar ? o.laminar_direct_max_h : o.turbulent_direct_max_h;
  if (a.h <= direct_max + 0.2) {
    if (auto d = step_direct(a, s2, ue2, nu); d && d->h <= direct_max)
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
    // Behind a bubble's transition: the most attached H (lowest) that meets the
    // prescribed U_e, else H falls at the allowed rate.
    const double hi = std::max(h_lo + 1e-3, std::min(a.h, o.max_h));
    if (auto r = find_root(a, s2, ue2, nu, h_lo, hi, samples, /*lowest=*/true))
      return {*r, true, r->h > h_singular || skin_friction(*r, nu) <= 0.0, true};
    const double h2 = std::max(h_lo, direct_max);
    if (auto r = step_inverse(a, s2, h2, nu)) return {*r, true, h2 > direct_max, true};
  }
  const double root_hi = std::min(h_hi, h_singular);
  if (root_hi > h_lo) {
    if (auto r = find_root(a, s2, ue2, nu, h_lo, root_hi, samples, /*lowest=*/false))
      return {*r, true, skin_friction(*r, nu) <= 0.0, true};
  }
  if (laminar) {
    if (auto r = step_inverse(a, s2, h_hi, nu)) return {*r, true, true, true};
  } else if (root_hi > h_lo) {
    const Sample* best = nullptr;
    for (const Sample& p : samples)
      if (p.layer && (!best || std::abs(p.g) < std::abs(best->g))) best = &p;
    if (best) return {*best->layer, true, true, true};
  } else if (auto r = step_inverse(a, s2, std::max(h_lo, std::min(a.h, h_singular)), nu)) {
    return {*r, true, true, true};
  }
  // No converged solution at all: carry the layer over unchanged (reported, never NaN).
  LayerState carried = a;
  carried.s_m = s2;
  carried.ue_mps = ue2;
  return {carried, true, true, false};
}

}  // namespace telltale::boundary_layer
