// SPDX-License-Identifier: GPL-3.0-or-later
// The case description: everything one analysis needs, built from the discipline spec
// structs (geometry::SailPlan, structure::MembraneSpec, wind::WindSpec, aero::Options)
// rather than copies of them. The project file (io/project.h) maps JSON onto this; the
// structure-only cases of the structure-only analyses run through the same description.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "aero/options.h"
#include "bodies/hull.h"
#include "bodies/shapes.h"
#include "boundary_layer/sail_options.h"
#include "core/validation.h"
#include "geometry/mesh.h"
#include "geometry/sail.h"
#include "structure/layouts.h"
#include "structure/membrane.h"
#include "structure/structures_grid.h"
#include "wind/wind.h"

namespace telltale::coupling {

enum class AnalysisKind {
  kAero,           ///< rigid mould, aerodynamics only
  kStructureOnly,  ///< membrane under a prescribed pressure (uniform or tabulated)
  kCoupled,        ///< paper Figure 6: aero steps, then one damped structural update per step
};
std::string to_string(AnalysisKind k);                       ///< "aero", "structure", "coupled"
AnalysisKind analysis_kind_from_string(const std::string&);  ///< throws ValidationError

/// A batten placed by height instead of grid row (the row is known once the
/// structures grid exists; the grid's region edges are put on the batten heights).
struct BattenPlacement {
  double height_fraction = 0.5;  ///< v along the luff, (0, 1)
  double length_fraction = 0.3;  ///< from the leech forward, fraction of the chord, (0, 1]
  double bending_stiffness_Nm2 = 50.0;
  double end_load_N = 0.0;
};

/// A fibre-layout preset (structure/layouts.h), expanded when the model is built.
enum class FibreLayoutKind { kCrossCut, kRadial, kString, kTriRadial };
std::string to_string(FibreLayoutKind k);  ///< "cross_cut", "radial", "string", "tri_radial"
struct FibreLayout {
  FibreLayoutKind kind = FibreLayoutKind::kTriRadial;
  structure::SailCorner corner = structure::SailCorner::kClew;  ///< radial / string only
  int count = 10;
  double strength_N_each = 1e4;
  double bow = 0.08;  ///< string only
};
/// The fibres a preset stands for (structure/layouts.h), in mould (u, v): what the
/// membrane is built with and what the fibre-layout editor draws.
std::vector<structure::Fibre> expand_fibre_layout(const FibreLayout& layout);

/// The longest sail name [bytes].
inline constexpr size_t kMaxSailNameBytes = 64;
/// Why `name` cannot name a sail (empty when it can): a sail's name goes into the result
/// files (OBJ groups, STEP products, summary rows), so it is 1 to kMaxSailNameBytes bytes
/// with no control character (line break, tab) and no path separator ('/', '\\').
std::string sail_name_problem(const std::string& name);

/// One sail: plan and mould, grids, membrane.
struct SailCase {
  geometry::SailPlan plan;
  int aero_chord_panels = 30;  ///< docs/theory.md §2: 30-40 equal chordwise panels
  int aero_span_panels = 10;
  Spacing aero_chord_spacing = Spacing::kEqual;
  Spacing aero_span_spacing = Spacing::kFullCosine;
  structure::StructuresGridSpec structure_grid;  ///< batten heights filled from `battens`
  structure::MembraneSpec membrane;              ///< material, fibres (free-form), constraints, PR
  std::vector<FibreLayout> fibre_layouts;
  std::vector<BattenPlacement> battens;

  Validator validate(const std::string& prefix) const;
};

/// Trim changes between "more cases" (paper Figure 6: new delta, twist, V_B, V_T, gamma, heel).
struct SailTrim {
  double sheeting_delta_deg = 0.0;  ///< added to the plan's sheeting angle
  double twist_delta_deg = 0.0;     ///< added to the head twist, linearly in v
  double camber_scale = 1.0;        ///< multiplies every station's camber ratio
};

/// Pressure of a structure-only case, along the node's CURRENT +normal (windward, as in
/// structure::NodeLoads): positive pushes to windward. Table: bilinear in mould (u, v).
struct PrescribedPressure {
  bool tabulated = false;
  double uniform_Pa = 0.0;
  std::vector<double> table_u;                ///< increasing, in [0, 1]
  std::vector<double> table_v;                ///< increasing, in [0, 1]
  std::vector<std::vector<double>> table_Pa;  ///< [v index][u index]
  double at(double u, double v) const;
  Validator validate(const std::string& prefix) const;
};

/// Coupled-loop settings (docs/theory.md §6). Convergence: for `convergence_window`
/// consecutive steps after relaxation started, the total-force change
/// |F_n - F_{n-1}| / |F_n| < force_tolerance_rel AND the largest node move of the step
/// < shape_tolerance_rel x the sail's luff length.
struct CouplingOptions {
  int relaxation_start_step = 40;  ///< first step that carries a structural update (paper: 40)
  int max_steps = 120;             ///< total steps (aero-only ones included)
  double damping = 0.5;            ///< fraction of the Newton displacement applied per step
  double force_tolerance_rel = 1e-3;
  double shape_tolerance_rel = 2e-4;
  int convergence_window = 3;
  int structure_iterations = 60;  ///< structure-only: Newton iteration budget
  Validator validate(const std::string& prefix = "coupling.") const;
};

struct Case {
  std::string name = "case";
  AnalysisKind kind = AnalysisKind::kCoupled;
  std::vector<SailCase> sails;
  geometry::RigAttitude attitude;  ///< heel, leeway
  std::vector<SailTrim> trims;     ///< one per sail, or empty = no change
  wind::WindSpec wind;
  aero::Options aero;
  CouplingOptions coupling;
  boundary_layer::SailOptions boundary_layer;  ///< the viscous stage (off by default)
  PrescribedPressure pressure;                 ///< structure-only cases
  /// Thick bodies beside the sails (docs/bodies.md), in the lattice's system when set: the
  /// project file's optional `mast` and `hull` sections (bodies/options_table.h).
  std::optional<bodies::MastSpec> mast;
  std::optional<bodies::HullSpec> hull;

  /// Every field checked; messages name the field (as its project-file path), value, limit.
  Validator validate() const;
};

/// The one check of a camber scale (a trim's, or the highest the best-trim table may try) on
/// sail k of `c`: the deepest station's camber_ratio times `scale` must stay within
/// geometry::kMaxCamberRatio. Adds a message naming `field`, `scale` and the largest scale
/// allowed (with the station and the limit) when it does not.
void check_camber_scale(const Case& c, size_t k, double scale, const std::string& field, Validator& v);

/// The plan of sail k with its trim applied (sheeting, twist, camber).
geometry::SailPlan trimmed_plan(const SailCase& sail, const SailTrim& trim);

}  // namespace telltale::coupling
