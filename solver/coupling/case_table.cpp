// SPDX-License-Identifier: GPL-3.0-or-later
// The one place where the limits of the case fields are written.
#include "coupling/case_table.h"

#include "geometry/sail_table.h"
#include "structure/membrane_table.h"

namespace telltale::coupling {

const opt::EnumNames<AnalysisKind> kAnalysisKindNames{{AnalysisKind::kCoupled, "coupled"},
                                                      {AnalysisKind::kAero, "aero"},
                                                      {AnalysisKind::kStructureOnly, "structure"}};
const opt::EnumNames<FibreLayoutKind> kFibreLayoutKindNames{{FibreLayoutKind::kCrossCut, "cross_cut"},
                                                            {FibreLayoutKind::kRadial, "radial"},
                                                            {FibreLayoutKind::kString, "string"},
                                                            {FibreLayoutKind::kTriRadial, "tri_radial"}};

namespace {

#define TT_REF(member)   \
  [](auto& o) -> auto& { \
    return o.member;     \
  }

opt::Table<Case> make_case() {
  return {opt::enumeration<Case>("analysis", "Analysis", kAnalysisKindNames,
                                 "coupled aero-structural loop, rigid-mould aerodynamics, or structure-only "
                                 "under `pressure`",
                                 TT_REF(kind))};
}

opt::Table<CouplingOptions> make_coupling() {
  using C = CouplingOptions;
  return {
      opt::scalar<C>("relaxation_start_step", "Relaxation start step", "", 1, 100000,
                     "first step with a structural update (the paper's 40)", TT_REF(relaxation_start_step)),
      opt::scalar<C>("max_steps", "Coupled steps", "", 1, 100000,
                     "step limit (aero-only steps included; `--steps` overrides)", TT_REF(max_steps)),
      opt::scalar<C>("damping", "Structural damping", "", 0.01, 1.0,
                     "fraction of the Newton displacement applied per step", TT_REF(damping)),
      opt::scalar<C>("force_tolerance_rel", "Force tolerance", "", 1e-9, 0.5,
                     "converged when abs(F_n - F_n-1)/abs(F_n) is below ...", TT_REF(force_tolerance_rel)),
      opt::scalar<C>("shape_tolerance_rel", "Shape tolerance", "", 1e-9, 0.5,
                     "... and the largest node move is below this x the luff length ...",
                     TT_REF(shape_tolerance_rel)),
      opt::scalar<C>("convergence_window", "Convergence window", "steps", 1, 1000,
                     "... for this many consecutive steps after relaxation starts",
                     TT_REF(convergence_window)),
      opt::scalar<C>("structure_iterations", "Structure iterations", "", 1, 10000,
                     "structure-only: Newton iteration limit", TT_REF(structure_iterations)),
  };
}

opt::Table<SailCase> make_grids() {
  using S = SailCase;
  return {
      opt::scalar<S>("aero_chord_panels", "Aero chord panels", "", 2, 200,
                     "chordwise aero panels (docs/theory.md §2: 30-40 equal)", TT_REF(aero_chord_panels)),
      opt::scalar<S>("aero_span_panels", "Aero span panels", "", 1, 200, "spanwise aero panels",
                     TT_REF(aero_span_panels)),
      opt::enumeration<S>("aero_chord_spacing", "Aero chord spacing", geometry::kSpacingNames,
                          "chordwise spacing", TT_REF(aero_chord_spacing)),
      opt::enumeration<S>("aero_span_spacing", "Aero span spacing", geometry::kSpacingNames,
                          "spanwise spacing", TT_REF(aero_span_spacing)),
      opt::scalar<S>("structure_chord_intervals", "Structure chord intervals", "", 1, 200,
                     "structures grid, chordwise", TT_REF(structure_grid.intervals_u)),
      opt::scalar<S>("structure_span_intervals", "Structure span intervals", "", 1, 200,
                     "structures grid, spanwise (regions split at the battens)",
                     TT_REF(structure_grid.intervals_v)),
  };
}

opt::Table<SailTrim> make_trim() {
  using T = SailTrim;
  return {
      opt::scalar<T>("sheeting_delta_deg", "Sheeting change", "deg", -45.0, 45.0,
                     "added to the plan's sheeting angle", TT_REF(sheeting_delta_deg)),
      opt::scalar<T>("twist_delta_deg", "Twist change", "deg", -45.0, 45.0, "at the head, linear in v",
                     TT_REF(twist_delta_deg)),
      opt::scalar<T>("camber_scale", "Camber scale", "", 0.0, 3.0, "multiplies every station's camber",
                     TT_REF(camber_scale)),
  };
}

opt::Table<FibreLayout> make_layout() {
  using L = FibreLayout;
  return {
      opt::enumeration<L>("kind", "Preset", kFibreLayoutKindNames, "fibre-layout preset", TT_REF(kind)),
      opt::enumeration<L>("corner", "Corner", structure::kSailCornerNames, "radial and string layouts",
                          TT_REF(corner)),
      opt::scalar<L>("count", "Fibre count", "", 1, 2000, "fibres of the preset", TT_REF(count)),
      opt::scalar<L>("strength_N_each", "Strength each (AE)", "N", 0.0, 1e9, "A E of one fibre",
                     TT_REF(strength_N_each)),
      opt::scalar<L>("bow", "Bow (string)", "", -0.5, 0.5, "string layout: bow of the fibres", TT_REF(bow)),
  };
}

opt::Table<BattenPlacement> make_batten() {
  using B = BattenPlacement;
  return {
      opt::scalar<B>("height_fraction", "Height (luff fraction)", "", 0.01, 0.99, "v along the luff",
                     TT_REF(height_fraction)),
      opt::scalar<B>("length_fraction", "Length (chord fraction)", "", 0.01, 1.0,
                     "from the leech forward, fraction of the chord", TT_REF(length_fraction)),
      opt::scalar<B>("bending_stiffness_Nm2", "Bending stiffness EI", "N m^2", 0.0, 1e6, "EI",
                     TT_REF(bending_stiffness_Nm2)),
      opt::scalar<B>("end_load_N", "End load", "N", 0.0, 1e5, "batten end load", TT_REF(end_load_N)),
  };
}

#undef TT_REF

}  // namespace

const opt::Table<Case>& case_table() {
  static const opt::Table<Case> t = make_case();
  return t;
}
const opt::Table<CouplingOptions>& coupling_table() {
  static const opt::Table<CouplingOptions> t = make_coupling();
  return t;
}
const opt::Table<SailCase>& sail_grids_table() {
  static const opt::Table<SailCase> t = make_grids();
  return t;
}
const opt::Table<SailTrim>& sail_trim_table() {
  static const opt::Table<SailTrim> t = make_trim();
  return t;
}
const opt::Table<FibreLayout>& fibre_layout_table() {
  static const opt::Table<FibreLayout> t = make_layout();
  return t;
}
const opt::Table<BattenPlacement>& batten_table() {
  static const opt::Table<BattenPlacement> t = make_batten();
  return t;
}

}  // namespace telltale::coupling
