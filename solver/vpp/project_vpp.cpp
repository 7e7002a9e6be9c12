// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/project_vpp.h"

#include <cmath>
#include <memory>

#include "core/constants.h"
#include "io/project_fields.h"
#include "vpp/boat_reader.h"
#include "vpp/righting.h"

namespace telltale::vpp {

const opt::EnumNames<SailForceKind> kSailForceKindNames{{SailForceKind::kTelltale, "telltale"},
                                                        {SailForceKind::kOrc, "orc"}};
const opt::EnumNames<AwaStart> kAwaStartNames{{AwaStart::kNeighbour, "neighbour"},
                                              {AwaStart::kDrawn, "drawn"}};
const opt::EnumNames<ReefSearch> kReefSearchNames{
    {ReefSearch::kScale, "scale"}, {ReefSearch::kLuff, "luff"}, {ReefSearch::kJoint, "joint"}};

namespace {

opt::Table<VppSettings> make_table() {
  using S = VppSettings;
  return {
      opt::enumeration<S>(
          "sail_forces", "Sail forces", kSailForceKindNames,
          "the polar's sail forces: Telltale's best-trim table from the flying shape, or the ORC 2013 tables",
          [](auto& s) -> auto& { return s.sail_forces; }),
      opt::scalar<S>(
          "heeling_moment_limit_Nm", "Heeling-moment limit", "N m", 1, 1e9,
          "limit of the best trim; null = the boat's righting moment at stability.max_heel_deg",
          [](auto& s) -> auto& { return s.heeling_moment_limit_Nm; }),
      opt::scalar<S>(
          "awa_min_deg", "First AWA", "deg", 10, 90, "first apparent wind angle of the table",
          [](auto& s) -> auto& { return s.awa_min_deg; }),
      opt::scalar<S>(
          "awa_max_deg", "Last AWA", "deg", 10, 90, "last apparent wind angle of the table",
          [](auto& s) -> auto& { return s.awa_max_deg; }),
      opt::scalar<S>(
          "awa_step_deg", "AWA step", "deg", 1, 80, "step between the table's apparent wind angles",
          [](auto& s) -> auto& { return s.awa_step_deg; }),
      opt::scalar<S>(
          "max_evaluations", "Runs per AWA", "", 2, 10000, "coupled runs the optimiser may spend per AWA",
          [](auto& s) -> auto& { return s.max_evaluations; }),
      opt::scalar<S>(
          "xtol_rel", "Trim tolerance", "", 1e-6, 0.5, "COBYLA's final step, relative to each trim range",
          [](auto& s) -> auto& { return s.xtol_rel; }),
      opt::scalar<S>(
          "run_force_tolerance_rel", "Run force tolerance", "", 1e-6, 1e-2,
          "the table's coupled runs converge to this force change a step (in place of "
          "coupling.force_tolerance_rel)",
          [](auto& s) -> auto& { return s.run_force_tolerance_rel; }),
      opt::enumeration<S>(
          "awa_start", "AWA start", kAwaStartNames,
          "each AWA from its neighbour's optimum (one continued run), or from the drawn trim (independent, "
          "as the sweep cases of --jobs run them)",
          [](auto& s) -> auto& { return s.awa_start; }),
      opt::scalar<S>(
          "reef_sail", "Reefed sail", "", -1, 7, "index of the sail the reef scales; -1 = no reef",
          [](auto& s) -> auto& { return s.reef_sail; }),
      opt::scalar<S>(
          "reef_luff", "Reef (shorter luff)", "", 0.3, 1,
          "a reef of the reefed sail as a shorter luff: its top fraction, lowered to the tack, for every "
          "run; "
          "1 = none (the force-scaling reef is tried instead)",
          [](auto& s) -> auto& { return s.reef_luff; }),
      opt::enumeration<S>(
          "reef_search", "Reef search", kReefSearchNames,
          "scale: a force-scaling reef (area reef^2, CE lowered), one of the optimiser's variables; luff: a "
          "shorter luff, its factor searched in [reef_min, reef_max] (golden section, each point a trim "
          "optimisation of that geometry) when the heel limit binds at reef_max; joint: the shorter luff's "
          "factor one of COBYLA's variables beside the trim's",
          [](auto& s) -> auto& { return s.reef_search; }),
      opt::scalar<S>(
          "reef_luff_tolerance", "Reef tolerance", "", 1e-3, 0.5,
          "reef_search luff: the search stops when its bracket of the luff factor is below this",
          [](auto& s) -> auto& { return s.reef_luff_tolerance; }),
      opt::scalar<S>(
          "sheeting_min_deg", "Sheeting min", "deg", -45, 45, "lowest sheeting change tried",
          [](auto& s) -> auto& { return s.bounds.sheeting_min_deg; }),
      opt::scalar<S>(
          "sheeting_max_deg", "Sheeting max", "deg", -45, 45, "highest sheeting change tried",
          [](auto& s) -> auto& { return s.bounds.sheeting_max_deg; }),
      opt::scalar<S>(
          "twist_min_deg", "Twist min", "deg", -30, 30, "lowest head-twist change tried",
          [](auto& s) -> auto& { return s.bounds.twist_min_deg; }),
      opt::scalar<S>(
          "twist_max_deg", "Twist max", "deg", -30, 30, "highest head-twist change tried",
          [](auto& s) -> auto& { return s.bounds.twist_max_deg; }),
      opt::scalar<S>(
          "flat_min", "Flat min", "", 0.1, 1.5, "lowest camber scale tried",
          [](auto& s) -> auto& { return s.bounds.flat_min; }),
      opt::scalar<S>(
          "flat_max", "Flat max", "", 0.1, 1.5, "highest camber scale tried",
          [](auto& s) -> auto& { return s.bounds.flat_max; }),
      opt::scalar<S>(
          "reef_min", "Reef min", "", 0.3, 1,
          "lowest reef (luff factor) tried, by the force-scaling reef or the luff search",
          [](auto& s) -> auto& { return s.bounds.reef_min; }),
      opt::scalar<S>(
          "reef_max", "Reef max", "", 0.3, 1, "highest reef tried",
          [](auto& s) -> auto& { return s.bounds.reef_max; }),
  };
}

}  // namespace

const opt::Table<VppSettings>& vpp_settings_table() {
  static const opt::Table<VppSettings> t = make_table();
  return t;
}

std::vector<double> awa_list(const VppSettings& s) {
  std::vector<double> out;
  const int n = static_cast<int>(std::floor((s.awa_max_deg - s.awa_min_deg) / s.awa_step_deg + 1e-9));
  for (int k = 0; k <= n; ++k) out.push_back(s.awa_min_deg + k * s.awa_step_deg);
  return out;
}

BestTrimOptions best_trim_options(const ProjectVpp& v) {
  BestTrimOptions o;
  o.awa_deg = awa_list(v.settings);
  o.aws_mps = v.aws_mps;
  o.bounds = v.settings.bounds;
  o.max_evaluations = v.settings.max_evaluations;
  o.xtol_rel = v.settings.xtol_rel;
  o.run_force_tolerance_rel = v.settings.run_force_tolerance_rel;
  o.reef_sail = v.settings.reef_sail;
  o.reef_luff = v.settings.reef_luff;
  o.reef_search = v.settings.reef_search;
  o.reef_luff_tolerance = v.settings.reef_luff_tolerance;
  o.awa_start = v.settings.awa_start;
  o.clr_depth_m = v.boat.clr_lever_m();
  o.heeling_moment_limit_Nm = v.settings.heeling_moment_limit_Nm.value_or(
      RightingMoment(v.boat).at_Nm(v.boat.stability.max_heel_deg * constants::kDegToRad));
  return o;
}

std::optional<ProjectVpp> read_project_vpp(const io::Project& project, const std::string& source) {
  if (project.vpp_section.is_null()) return std::nullopt;
  ProjectVpp out;
  auto diag = std::make_shared<io::Diagnostics>();
  {
    io::JsonReader r(project.vpp_section, "vpp", diag);
    {
      auto b = r.object("boat", true);
      out.boat = read_boat_fields(b);
    }
    io::read_fields(r, vpp_settings_table(), out.settings);
    out.aws_mps = r.numbers("aws_mps", 0.5, 40.0, "m/s", 1, 20, out.aws_mps);
  }  // the readers report unread keys as they close
  Validator v;
  for (const auto& e : diag->errors) v.require(false, source + ": " + e);
  if (v.ok()) {
    opt::check_fields(vpp_settings_table(), out.settings, "vpp.", v);
    v.require(out.settings.awa_min_deg <= out.settings.awa_max_deg,
              "vpp.awa_max_deg = " + std::to_string(out.settings.awa_max_deg) +
                  " deg, violated constraint: vpp.awa_min_deg <= vpp.awa_max_deg");
    v.merge(validate(out.boat));
    v.merge(best_trim_options(out).validate(project.analysis));
  }
  v.throw_if_any();
  out.warnings = diag->warnings;
  for (const auto& w : dsyhs_range_warnings(out.boat)) out.warnings.push_back(w);
  return out;
}

}  // namespace telltale::vpp
