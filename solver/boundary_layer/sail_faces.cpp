// SPDX-License-Identifier: GPL-3.0-or-later
#include "boundary_layer/sail_faces.h"

#include <algorithm>
#include <string>

#include "core/validation.h"

namespace telltale::boundary_layer {
namespace {

void validate_sizes(int ni, int nj, std::size_t centres, std::size_t windward, std::size_t leeward) {
  Validator v;
  v.in_range("panels_i", ni, 2, 1e6);
  v.in_range("panels_j", nj, 1, 1e6);
  const std::size_t n = static_cast<std::size_t>(std::max(ni, 0)) * static_cast<std::size_t>(std::max(nj, 0));
  const auto same = [&](const char* field, std::size_t got) {
    v.require(got == n, std::string(field) + " has " + std::to_string(got) +
                            " values, violated constraint: panels_i x panels_j = " + std::to_string(n));
  };
  same("panel_centre_gff_m", centres);
  same("windward_velocity_gff_mps", windward);
  same("leeward_velocity_gff_mps", leeward);
  v.throw_if_any();
}

void resize(FaceLayer& f, std::size_t n, int strips) {
  f.cf.assign(n, 0.0);
  f.delta_star_m.assign(n, 0.0);
  f.theta_m.assign(n, 0.0);
  f.h.assign(n, 0.0);
  f.state.assign(n, FlowState::kLaminar);
  f.transition_s_m.assign(static_cast<std::size_t>(strips), -1.0);
}

// One strip of one face: stations at the luff (s = 0, half a panel ahead of the first
// centre, with the first panel's speed: a sharp edge) and at the panel centres.
bool march_strip(int ni, int j, std::span<const Vec3> centre, std::span<const Vec3> velocity,
                 const Options& o, FaceLayer& out) {
  const auto at = [&](int i) { return static_cast<std::size_t>(j * ni + i); };
  std::vector<double> s{0.0}, ue;
  const Vec3 luff = centre[at(0)] - 0.5 * (centre[at(1)] - centre[at(0)]);
  double speed_max = 0.0;
  for (int i = 0; i < ni; ++i) speed_max = std::max(speed_max, velocity[at(i)].norm());
  // The march divides by ue: a stagnant panel (never on an attached sail) is floored.
  const auto speed = [&](int i) { return std::max(velocity[at(i)].norm(), 1e-3 * speed_max + 1e-9); };
  ue.push_back(speed(0));
  Vec3 prev = luff;
  for (int i = 0; i < ni; ++i) {
    s.push_back(s.back() + std::max((centre[at(i)] - prev).norm(), 1e-9));
    ue.push_back(speed(i));
    prev = centre[at(i)];
  }
  const Result r = march(s, ue, o);
  for (int i = 0; i < ni; ++i) {
    const Station& st = r.stations[static_cast<std::size_t>(i + 1)];
    out.cf[at(i)] = st.cf;
    out.delta_star_m[at(i)] = st.delta_star_m;
    out.theta_m[at(i)] = st.theta_m;
    out.h[at(i)] = st.h;
    out.state[at(i)] = st.state;
  }
  if (r.transition_s_m) out.transition_s_m[static_cast<std::size_t>(j)] = *r.transition_s_m;
  return r.termination == Termination::kCompleted;
}

}  // namespace

SailLayers march_sail_faces(int panels_i, int panels_j, std::span<const Vec3> panel_centre_gff_m,
                            std::span<const Vec3> windward_velocity_gff_mps,
                            std::span<const Vec3> leeward_velocity_gff_mps, const Options& options) {
  validate_sizes(panels_i, panels_j, panel_centre_gff_m.size(), windward_velocity_gff_mps.size(),
                 leeward_velocity_gff_mps.size());
  options.validate().throw_if_any();
  SailLayers out;
  out.panels_i = panels_i;
  out.panels_j = panels_j;
  const std::size_t n = panel_centre_gff_m.size();
  resize(out.windward, n, panels_j);
  resize(out.leeward, n, panels_j);
  for (int j = 0; j < panels_j; ++j) {
    if (!march_strip(panels_i, j, panel_centre_gff_m, windward_velocity_gff_mps, options, out.windward))
      ++out.degraded_strips;
    if (!march_strip(panels_i, j, panel_centre_gff_m, leeward_velocity_gff_mps, options, out.leeward))
      ++out.degraded_strips;
  }
  return out;
}

}  // namespace telltale::boundary_layer
