// SPDX-License-Identifier: GPL-3.0-or-later
// The case's mast and hull into the lattice's configuration (docs/bodies.md "Bodies beside
// the sails"): after the sails, so the sails keep their component ids.
#include <algorithm>
#include <optional>
#include <string>
#include <string_view>

#include "bodies/hull.h"
#include "bodies/shapes.h"
#include "coupling/detail/stage.h"
#include "coupling/mast_placement.h"

namespace telltale::coupling {

void add_bodies(const Case& c, aero::Configuration& config) {
  if (c.mast) config.add_body(std::string(kMastBodyName), bodies::mast_mesh(*c.mast));
  if (c.hull) config.add_body(std::string(kHullBodyName), bodies::hull_mesh(*c.hull));
}

std::optional<aero::ComponentId> body_component(const RunState& run, std::string_view name) {
  if (!run.solver) return std::nullopt;
  for (const aero::Component& k : run.solver->configuration().components())
    if (k.kind == aero::ComponentKind::kBody && k.name == name) return k.id;
  return std::nullopt;
}

bodies::MastSpec mast_ahead_of_luff(const std::vector<SailCase>& sails) {
  bodies::MastSpec m;
  if (sails.empty()) return m;
  const SailCase* main = &sails.front();
  for (const SailCase& s : sails)
    if (s.plan.tack_gff_m.x() > main->plan.tack_gff_m.x()) main = &s;
  const Vec3 tack = main->plan.tack_gff_m;
  const Vec3 head = main->plan.head_point_gff_m();
  // The section's aft edge is chord/2 behind its centre (rotation 0: chord along +X); the
  // luff's foremost point is the lower of tack and head in X (a raked luff goes aft).
  const double luff_x = std::min(tack.x(), head.x());
  m.foot_gff_m = Vec3(luff_x - 0.5 * m.chord_m - kMastLuffGap_m, tack.y(), 0.0);
  m.height_m = std::max(tack.z(), head.z()) + kMastTopAboveHead_m;
  return m;
}

}  // namespace telltale::coupling
