// SPDX-License-Identifier: GPL-3.0-or-later
// Base materials and fibre strengths, converted to A*E per metre of width [N/m].
#include "core/constants.h"
#include "structure/membrane.h"

namespace telltale::structure {

BaseMaterial BaseMaterial::film(double e_md, double e_td, double e_bias, double t, int layers,
                                bool md_along_u) {
  const double n = static_cast<double>(layers) * t;
  BaseMaterial m;
  m.strength_u_N_per_m = (md_along_u ? e_md : e_td) * n;
  m.strength_v_N_per_m = (md_along_u ? e_td : e_md) * n;
  m.strength_diagonal_N_per_m = e_bias * n;
  return m;
}

// A bar of stiffness AE and length L in a cell of area A_c adds AE L n_i n_j n_k n_l / A_c to
// the plane-stress stiffness C_ijkl. Square cell h x h: the u (or v) edge cords, one per cell
// net, give C11 += S_u; the two diagonals (AE = S_d h / sqrt2 each, length h sqrt2) give
// C11 = C22 = C12 = C66 += S_d / 2. An isotropic film needs C11 = E t / (1 - nu^2) and
// C12 = C66 = nu C11 with the lattice's forced nu = 1/3: S_u = S_v = S_d = 0.75 E t.
BaseMaterial BaseMaterial::isotropic_film(double modulus_Pa, double thickness_m, int layers) {
  const double s = 0.75 * modulus_Pa * thickness_m * static_cast<double>(layers);
  return {s, s, s};
}

BaseMaterial BaseMaterial::woven(double fill, double warp, double bias, bool fill_along_u) {
  return {fill_along_u ? fill : warp, fill_along_u ? warp : fill, bias};
}

double Fibre::strength_from_denier(double denier, double modulus_GPa, double density_kg_m3) {
  // denier = grams per 9000 m, so the cross-section A = (denier / 9e6 kg/m) / density.
  const double area_m2 = denier / 9.0e6 / density_kg_m3;
  return area_m2 * modulus_GPa * 1e9;
}

}  // namespace telltale::structure
