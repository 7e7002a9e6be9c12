// SPDX-License-Identifier: GPL-3.0-or-later
// The treecode's expansions (aero/detail/treecode.h, docs/theory.md §3): the multi-index
// tables of the Cartesian Taylor expansions of 1 / |x - y|, their coefficients (Lindsay &
// Krasny recurrence), the monomials, the Gauss-Legendre rule of the segments' moments and the
// vectorised M2L and moment loops. Used by aero/treecode.cpp only.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/types.h"

namespace telltale::aero::tree {

constexpr int kMaxOrder = 16;

/// Multi-indices of total degree <= P (ordered by degree) and the index tables the
/// expansions need; p = the expansion order, P = p + 1 (velocity_at needs a_{k + e_c}).
struct Tables {
  int p = 0, P = 0;
  int count_p = 0, count_P = 0;  ///< multi-indices of degree <= p, <= P
  std::vector<std::array<int, 3>> e;
  std::vector<std::array<int, 3>> minus1, minus2, plus1;  ///< index of k -/+ e_c (-1: none)
  std::vector<double> c1, c2;                             ///< recurrence constants
  struct Pair {
    int j, k, n;
    double c;
  };
  /// M2L terms, j-major: for each j, k = 0, 1, ... (by degree) with |j| + |k| <= p, so a
  /// lower order q takes, for each j of degree <= q, the first count[q - |j|] of them.
  std::vector<int> m2l_n;      ///< index of j + k
  std::vector<double> m2l_c;   ///< (-1)^|j| C(k + j, j)
  std::vector<int> m2l_off;    ///< first term of j
  std::vector<int> deg;        ///< |k|
  std::vector<int> count;      ///< count[q]: the multi-indices of degree <= q
  std::vector<int> m2l_count;  ///< m2l_count[q]: the M2L terms of a pair at order q
  std::vector<Pair> shift;     ///< (j, k, k - j, C(k, j)), j <= k, |k| <= p (M2M, L2L)
  std::vector<int> lut;

  int id(int i, int j, int k) const {
    if (i < 0 || j < 0 || k < 0 || i + j + k > P) return -1;
    return lut[size_t((i * (P + 1) + j) * (P + 1) + k)];
  }

  explicit Tables(int order);

  /// The order a far pair of size ratio rho = (r_t + r_s) / distance needs for the error of
  /// the worst accepted pair (ratio theta at order p): rho^q <= theta^p.
  int pair_order(double rho, double log_budget) const {
    return rho > 0.0 ? std::clamp(int(std::ceil(log_budget / std::log(rho))), 1, p) : 1;
  }

  /// a_k(R) for every multi-index of the first `count` (by degree).
  void taylor(const Vec3& R, int count, double* a) const;
  /// m[k] = x^k for the first n multi-indices (by degree; n < 0: all of degree <= p):
  /// products of the coordinates' powers, independent of each other (a recurrence over the
  /// earlier monomials waited on its own stores).
  void monomials(const Vec3& x, double* m, int n = -1) const;
};

/// The tables of one order (built once, shared by every tree of that order).
const Tables& tables(int order);

/// Gauss-Legendre nodes on [-1/2, 1/2] and weights summing to 1, exact to degree 2 n - 1.
void gauss(int n, std::vector<double>& t, std::vector<double>& w);

/// L_bj += sum_k c_jk a_{j + k} M_bk for |j| + |k| <= q (one far pair, M2L).
void m2l_terms(const Tables& T, int q, const double* a, const double* M, double* L);

/// The curl of a local expansion L (3 x count_p, b-major) as coefficients of the monomials
/// of degree <= p - 1: W_a[i] = eps_abc (i_c + 1) L_b[i + e_c], so that at t from the
/// centre eps_abc d_c Psi_b = sum_i W_a[i] t^i (the L2P of every point of a leaf then is
/// three dot products). W: 3 x count[p - 1], a-major.
void curl_coefficients(const Tables& T, const double* L, double* W);

/// (W_0 . m, W_1 . m, W_2 . m) over the first n entries (W a-major, n apart).
Vec3 dot3(int n, const double* m, const double* W);

/// w[c] += weight * mono[c] (one Gauss point of a segment's moments).
void add_weighted(int nc, double weight, const double* mono, double* w);

/// M_bc += q_b w_c (a segment's moments from its weighted monomial sums).
void add_moments(int nc, const Vec3& q, const double* w, double* M);

}  // namespace telltale::aero::tree
