// SPDX-License-Identifier: GPL-3.0-or-later
// The one place where the limits of the aero options are written (docs/project-format.md
// `aero` is checked against this table by tests/io).
#include "aero/options_table.h"

namespace telltale::aero {

const opt::EnumNames<LatticeLayout> kLatticeLayoutNames{
    {LatticeLayout::kQuarterChordShift, "quarter_chord_shift"}, {LatticeLayout::kUnshifted, "unshifted"}};
const opt::EnumNames<AeroMode> kAeroModeNames{{AeroMode::kTimeStepping, "time_stepping"},
                                              {AeroMode::kSteady, "steady"}};
const opt::EnumNames<SpanCollocation> kSpanCollocationNames{
    {SpanCollocation::kStripMiddle, "strip_middle"}, {SpanCollocation::kParameterMiddle, "parameter_middle"}};
const opt::EnumNames<ReferenceArea> kReferenceAreaNames{{ReferenceArea::kPlanform, "planform"},
                                                        {ReferenceArea::kCurved, "curved"}};
const opt::EnumNames<CoreModel> kCoreModelNames{{CoreModel::kVatistas2, "vatistas2"},
                                                {CoreModel::kVatistas1, "vatistas1"},
                                                {CoreModel::kSingular, "singular"}};
const opt::EnumNames<LinearSolverPolicy> kLinearSolverNames{{LinearSolverPolicy::kAuto, "auto"},
                                                            {LinearSolverPolicy::kDirectOnly, "direct"},
                                                            {LinearSolverPolicy::kGmresOnly, "gmres"}};
const opt::EnumNames<VelocityEvaluator> kVelocityEvaluatorNames{{VelocityEvaluator::kDirect, "direct"},
                                                                {VelocityEvaluator::kTreecode, "treecode"},
                                                                {VelocityEvaluator::kAuto, "auto"}};

namespace {

#define TT_REF(member)   \
  [](auto& o) -> auto& { \
    return o.member;     \
  }

opt::Table<Options> make_table() {
  using O = Options;
  return {
      opt::enumeration<O>("mode", "Aero mode", kAeroModeNames,
                          "time_stepping (the paper's free wake) or steady (one solve, fixed wake)",
                          TT_REF(mode)),
      opt::scalar<O>("steady_wake_relaxations", "Steady wake relaxations", "", 0, 20,
                     "steady mode: wake relaxations after the straight-wake solve (one factorisation each)",
                     TT_REF(steady_wake_relaxations)),
      opt::scalar<O>("steady_wake_rows", "Steady wake rows", "", 1, 1000,
                     "steady mode: point rows per trailing line, geometric spacing",
                     TT_REF(steady_wake_rows)),
      opt::enumeration<O>("layout", "Lattice layout", kLatticeLayoutNames,
                          "ring and collocation layout (\"unshifted\" is the paper's)", TT_REF(layout)),
      opt::scalar<O>("mirror", "Water reflection plane", "", 0, 1,
                     "reflection plane Z = 0 for every singularity", TT_REF(mirror)),
      opt::scalar<O>("wake_row_chords", "Wake row length", "chords", 0.01, 5.0,
                     "time step as wake-row length in mean chords", TT_REF(wake_row_chords)),
      opt::scalar<O>("time_step_s", "Time step", "s", 1e-6, 100.0, "overrides wake_row_chords when set",
                     TT_REF(time_step_s)),
      opt::scalar<O>("freeze_wake_after_steps", "Freeze wake after", "steps", 0, 1000000,
                     "wake free until this step, then convected with the onset flow only",
                     TT_REF(freeze_wake_after_steps)),
      opt::scalar<O>("max_wake_rows", "Max wake rows", "", 0, 100000,
                     "older rows are dropped; 0 = tied to force_tolerance", TT_REF(max_wake_rows)),
      opt::scalar<O>("wake_merge_after_chords", "Merge wake after", "chords", 0.0, 100000.0,
                     "far-wake rows beyond this distance merged in pairs (again at 2x, 4x ...); 0 = off",
                     TT_REF(wake_merge_after_chords)),
      opt::scalar<O>("wake_standoff_fraction", "Wake standoff", "", 1e-4, 1.0,
                     "a wake point that crossed a panel is put back at this fraction of the panel size",
                     TT_REF(wake_standoff_fraction)),
      opt::enumeration<O>("core_model", "Vortex core model", kCoreModelNames,
                          "velocity regularisation of a vortex segment", TT_REF(core_model)),
      opt::scalar<O>("bound_core_fraction", "Bound core", "", 0.0, 0.5,
                     "core radius of bound segments, fraction of the smaller panel side",
                     TT_REF(bound_core_fraction)),
      opt::scalar<O>("wake_core_fraction", "Wake core", "", 0.0, 2.0,
                     "core radius of wake segments, fraction of the shedding panel's smaller side",
                     TT_REF(wake_core_fraction)),
      opt::scalar<O>("convection_core_fraction", "Convection core", "", 0.0, 2.0,
                     "core of the bound segments when convecting wake points",
                     TT_REF(convection_core_fraction)),
      opt::scalar<O>("wake_core_growth_per_chord", "Wake core growth", "", 0.0, 1.0,
                     "wake core growth per chord travelled, fraction of the mean chord",
                     TT_REF(wake_core_growth_per_chord)),
      opt::enumeration<O>("linear_solver", "Linear solver", kLinearSolverNames,
                          "LU reused, refactored or GMRES after a geometry change", TT_REF(linear_solver)),
      opt::scalar<O>("gmres_threshold_unknowns", "GMRES above", "unknowns", 1, 1e7,
                     "auto: GMRES instead of a new LU above this many unknowns",
                     TT_REF(gmres_threshold_unknowns)),
      opt::scalar<O>("gmres_tolerance", "GMRES tolerance", "", 1e-15, 1e-2, "relative residual",
                     TT_REF(gmres_tolerance)),
      opt::scalar<O>("gmres_max_iterations", "GMRES iterations", "", 1, 10000, "GMRES iteration limit",
                     TT_REF(gmres_max_iterations)),
      opt::scalar<O>("matrix_free_above_unknowns", "Matrix-free above", "unknowns", 1, 1e7,
                     "GMRES without the influence matrix (treecode products, block preconditioner) above "
                     "this many unknowns",
                     TT_REF(matrix_free_above_unknowns)),
      opt::scalar<O>("threads", "Threads", "", 0, 1024, "OpenMP threads; 0 = the OpenMP default",
                     TT_REF(threads)),
      opt::enumeration<O>(
          "velocity_evaluator", "Wake velocity evaluator", kVelocityEvaluatorNames,
          "wake velocities summed directly, by the treecode, or auto: whichever is cheaper per evaluation "
          "(the matrix stays direct)",
          TT_REF(velocity_evaluator)),
      opt::scalar<O>("tree_opening_angle", "Treecode opening angle", "", 0.05, 0.9,
                     "treecode: (cluster radii) / distance below which the expansions are used",
                     TT_REF(tree_opening_angle)),
      opt::scalar<O>("tree_order", "Treecode order", "", 1, 15, "treecode: Taylor order of the expansions",
                     TT_REF(tree_order)),
      opt::scalar<O>("tree_leaf_size", "Treecode leaf size", "", 1, 100000,
                     "treecode: segments or points per leaf, summed directly", TT_REF(tree_leaf_size)),
      opt::scalar<O>(
          "flow_survey_every_steps", "Flow survey every", "steps", 0, 1000000,
          "off-body streamlines and a speed slice every this many steps and at the run's end; 0 = off",
          TT_REF(flow_survey_every_steps)),
      opt::scalar<O>("flow_survey_seeds_per_height", "Flow survey seeds", "", 1, 200,
                     "off-body streamlines seeded upstream at each of 3 heights (slots seeded too)",
                     TT_REF(flow_survey_seeds_per_height)),
      opt::scalar<O>("flow_survey_slice_height_fraction", "Flow survey slice height", "", 0.0, 1.0,
                     "height of the speed slice, fraction of the rig's top",
                     TT_REF(flow_survey_slice_height_fraction)),
      opt::scalar<O>("flow_survey_volume_levels", "Flow survey volume levels", "", 0, 64,
                     "node layers of the speed volume the views cut a movable slice from; 0 = none "
                     "(the slice stays at its height)",
                     TT_REF(flow_survey_volume_levels)),
      opt::scalar<O>("force_tolerance", "Aero force tolerance", "", 1e-12, 0.5,
                     "aero-only convergence: estimated remaining relative force change",
                     TT_REF(force_tolerance)),
      opt::scalar<O>("convergence_window", "Aero convergence window", "steps", 1, 1000,
                     "consecutive steps below force_tolerance", TT_REF(convergence_window)),
      opt::scalar<O>("min_steps", "Aero minimum steps", "", 1, 100000, "steps before convergence is declared",
                     TT_REF(min_steps)),
      opt::scalar<O>("divergence_speed_ratio", "Divergence speed ratio", "", 2.0, 1e6,
                     "diverged when a wake point moves faster than this multiple of V_R, or a ring strength "
                     "exceeds it times the flow speed times the mean chord",
                     TT_REF(divergence_speed_ratio)),
      opt::scalar<O>("divergence_force_coefficient", "Divergence force coefficient", "", 1.0, 1e6,
                     "diverged when a sail's force exceeds this multiple of its area times the largest onset "
                     "dynamic pressure on it (a sail's is at most ~3)",
                     TT_REF(divergence_force_coefficient)),
      opt::enumeration<O>("reference_area", "Reference area kind", kReferenceAreaNames,
                          "default S_R: planform (sail-plan chords, as sail coefficients) or curved",
                          TT_REF(reference_area)),
      opt::enumeration<O>("spanwise_collocation", "Spanwise collocation", kSpanCollocationNames,
                          "strip_middle (between the grid lines) or parameter_middle (of the spacing law)",
                          TT_REF(spanwise_collocation)),
      opt::scalar<O>("reference_area_m2", "Reference area", "m^2", 1e-6, 1e5,
                     "S_R; null = total sail area of the kind above", TT_REF(reference_area_m2)),
      opt::scalar<O>("reference_height_m", "Reference height", "m", 0.0, 1000.0,
                     "z_ref; null = area centroid height", TT_REF(reference_height_m)),
      opt::scalar<O>("reference_speed_mps", "Reference speed", "m/s", 1e-3, 100.0,
                     "V_R; null = abs(V_A) at the reference height", TT_REF(reference_speed_mps)),
      opt::scalar<O>("air_density_kgm3", "Air density", "kg/m^3", 0.5, 2.0, "rho", TT_REF(air_density_kgm3)),
  };
}

#undef TT_REF

}  // namespace

const opt::Table<Options>& options_table() {
  static const opt::Table<Options> table = make_table();
  return table;
}

}  // namespace telltale::aero
