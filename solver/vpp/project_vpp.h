// SPDX-License-Identifier: GPL-3.0-or-later
// The project file's optional "vpp" section (docs/project-format.md, `vpp`): the boat
// (the fields of the boat file, vpp/boat_reader.h), the source of the sail forces, and
// the best-trim sweep's settings through the one option table (vpp_settings_table()).
// io keeps the section as written (io::Project::vpp_section: io does not link the VPP);
// read_project_vpp() checks every value with its JSON path, then the whole boat.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/option_table.h"
#include "io/project.h"
#include "vpp/best_trim.h"
#include "vpp/boat.h"

namespace telltale::vpp {

enum class SailForceKind { kTelltale, kOrc };
extern const opt::EnumNames<SailForceKind> kSailForceKindNames;  ///< "telltale", "orc"
extern const opt::EnumNames<AwaStart> kAwaStartNames;            ///< "neighbour", "drawn"
extern const opt::EnumNames<ReefSearch> kReefSearchNames;        ///< "scale", "luff", "joint"

/// The scalar settings of the section (the AWA range, the optimiser, the trim bounds).
struct VppSettings {
  SailForceKind sail_forces = SailForceKind::kTelltale;
  std::optional<double> heeling_moment_limit_Nm;  ///< unset: the boat's RM at its heel limit
  double awa_min_deg = 20.0;
  double awa_max_deg = 60.0;
  double awa_step_deg = 5.0;
  int max_evaluations = 40;
  double xtol_rel = 2e-2;
  double run_force_tolerance_rel = 2e-4;
  int reef_sail = 0;
  double reef_luff = 1.0;
  ReefSearch reef_search = ReefSearch::kScale;
  double reef_luff_tolerance = 0.05;
  AwaStart awa_start = AwaStart::kNeighbour;
  BestTrimBounds bounds;
};
const opt::Table<VppSettings>& vpp_settings_table();

struct ProjectVpp {
  Boat boat;
  VppSettings settings;
  std::vector<double> aws_mps = {5.0, 8.0, 11.0};  ///< the table's apparent wind speeds
  std::vector<std::string> warnings;               ///< unknown keys, DSYHS extrapolations
};

/// The AWA list of the settings: awa_min, awa_min + step, ... up to awa_max (inclusive).
std::vector<double> awa_list(const VppSettings& s);

/// The best-trim options of the section for `base`: the AWAs, wind speeds, bounds and the
/// heeling-moment limit (the given one, or the boat's righting moment at its
/// stability.max_heel_deg), the lever below the water from the boat's centre of lateral
/// resistance (0.45 T unless given, as the equilibrium's).
BestTrimOptions best_trim_options(const ProjectVpp& v);

/// std::nullopt when the project has no "vpp" section. Throws ValidationError listing
/// every problem (JSON path, value, limit).
std::optional<ProjectVpp> read_project_vpp(const io::Project& project, const std::string& source = "project");

}  // namespace telltale::vpp
