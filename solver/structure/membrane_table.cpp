// SPDX-License-Identifier: GPL-3.0-or-later
// The one place where the limits of the membrane fields are written.
#include "structure/membrane_table.h"

namespace telltale::structure {

const opt::EnumNames<SailEdge> kSailEdgeNames{{SailEdge::kLuff, "luff"},
                                              {SailEdge::kLeech, "leech"},
                                              {SailEdge::kFoot, "foot"},
                                              {SailEdge::kHead, "head"}};
const opt::EnumNames<SailCorner> kSailCornerNames{
    {SailCorner::kTack, "tack"}, {SailCorner::kClew, "clew"}, {SailCorner::kHead, "head"}};

namespace {

#define TT_REF(member)   \
  [](auto& o) -> auto& { \
    return o.member;     \
  }

// Strengths up to 1e9 N/m: a 1 mm carbon laminate (E ~ 100 GPa) is 1e8 N/m.
constexpr double kMaxStrength_N_per_m = 1e9;

opt::Table<MembraneSpec> make_membrane() {
  using M = MembraneSpec;
  return {
      opt::scalar<M>("poisson_ratio", "Poisson ratio", "", 0.0, 0.49, "PR of paper eq. 10 (< 0.5)",
                     TT_REF(poisson_ratio)),
      opt::scalar<M>("initial_normal_displacement_m", "Initial displacement", "m", 0.0, 1.0,
                     "the paper's small starting displacement", TT_REF(initial_normal_displacement_m)),
      opt::scalar<M>("areal_mass_kg_m2", "Areal mass", "kg/m^2", 0.0, 10.0, "membrane weight",
                     TT_REF(areal_mass_kg_m2)),
  };
}

opt::Table<BaseMaterial> make_material() {
  using B = BaseMaterial;
  return {
      opt::scalar<B>("strength_u_N_per_m", "Strength u", "N/m", 0.0, kMaxStrength_N_per_m,
                     "A E per metre of material width along u (chordwise cords)", TT_REF(strength_u_N_per_m)),
      opt::scalar<B>("strength_v_N_per_m", "Strength v", "N/m", 0.0, kMaxStrength_N_per_m,
                     "along v (spanwise cords)", TT_REF(strength_v_N_per_m)),
      opt::scalar<B>("strength_diagonal_N_per_m", "Strength diagonal", "N/m", 0.0, kMaxStrength_N_per_m,
                     "both diagonals (shear / bias)", TT_REF(strength_diagonal_N_per_m)),
  };
}

#undef TT_REF

}  // namespace

const opt::Table<MembraneSpec>& membrane_table() {
  static const opt::Table<MembraneSpec> t = make_membrane();
  return t;
}
const opt::Table<BaseMaterial>& material_table() {
  static const opt::Table<BaseMaterial> t = make_material();
  return t;
}

}  // namespace telltale::structure
