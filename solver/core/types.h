// SPDX-License-Identifier: GPL-3.0-or-later
// Shared value types of the solver. Frame: the Ground-Fixed Frame (GFF) of the paper:
// X horizontal and "downwind", Y to starboard, Z up; the calm water is Z = 0.
#pragma once
#include <Eigen/Core>
#include <cassert>
#include <vector>

namespace telltale {

using Vec3 = Eigen::Vector3d;

/// A structured surface grid of (ni x nj) vertices, stored i-fastest.
/// On a sail, i runs chordwise from luff (i = 0) to leech (i = ni-1) and
/// j runs spanwise from foot (j = 0) to head (j = nj-1). Coordinates in the GFF [m].
struct StructuredGrid {
  int ni = 0;
  int nj = 0;
  std::vector<Vec3> points_gff_m;

  StructuredGrid() = default;
  StructuredGrid(int ni_, int nj_)
      : ni(ni_), nj(nj_), points_gff_m(static_cast<size_t>(ni_ * nj_), Vec3::Zero()) {}

  Vec3& at(int i, int j) {
    assert(i >= 0 && i < ni && j >= 0 && j < nj);
    return points_gff_m[static_cast<size_t>(j * ni + i)];
  }
  const Vec3& at(int i, int j) const {
    assert(i >= 0 && i < ni && j >= 0 && j < nj);
    return points_gff_m[static_cast<size_t>(j * ni + i)];
  }
  int panels_i() const { return ni - 1; }
  int panels_j() const { return nj - 1; }
  int panel_count() const { return (ni - 1) * (nj - 1); }
};

}  // namespace telltale
