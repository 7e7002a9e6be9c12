// SPDX-License-Identifier: GPL-3.0-or-later
// The mould parameters (u, v) of a structured grid's columns and rows: one type for the aero
// grid (docs/theory.md §2: equal chordwise, full-cosine up the span), the structures grid
// (equal, rows on the battens) and the membrane's fibre mapping. In core because both the
// geometry and the structure libraries use it (structure does not depend on geometry).
#pragma once
#include <vector>

namespace telltale {

enum class Spacing {
  kEqual,       ///< t_k = k / n
  kFullCosine,  ///< t_k = (1 - cos(pi k / n)) / 2: small at both ends
  kHalfCosine,  ///< t_k = 1 - cos(pi k / (2 n)): small at t = 0 only
};

/// n + 1 parameter values 0 = t_0 < ... < t_n = 1. Throws ValidationError if n is outside
/// [1, 2000].
std::vector<double> spacing_values(int n, Spacing spacing);

/// n + 1 values 0 = t_0 < ... < t_n = 1 in regions [0, b_1], [b_1, b_2], ..., [b_k, 1] (the
/// batten heights b, strictly increasing inside (0, 1), fewer than n), each region getting
/// intervals in proportion to its height (at least one) and equally spaced inside.
/// `batten_rows` receives the index of the value on each b. The caller validates b and n.
std::vector<double> batten_aligned_values(int n, const std::vector<double>& batten_heights,
                                          std::vector<int>& batten_rows);

/// Parameter of every grid column i (u, size ni) and row j (v, size nj); vertex (i, j) of the
/// grid lies at S(u[i], v[j]) on its mould. u runs luff (0) -> leech (1), v foot (0) -> head (1).
struct GridParameters {
  std::vector<double> u;
  std::vector<double> v;

  bool empty() const { return u.empty() && v.empty(); }
  /// Equally spaced parameters of an ni x nj grid (ni, nj in [2, 2001]).
  static GridParameters equal(int ni, int nj);
};

}  // namespace telltale
