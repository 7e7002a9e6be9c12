// SPDX-License-Identifier: GPL-3.0-or-later
#include "coupling/detail/shape_carry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>
#include <string>

namespace telltale::coupling {
namespace {

// Local frame at node (i, j) as the columns (e_u, e_v, n); false if degenerate.
bool local_frame(const StructuredGrid& g, int i, int j, Eigen::Matrix3d& f) {
  const Vec3 du = g.at(std::min(i + 1, g.ni - 1), j) - g.at(std::max(i - 1, 0), j);
  const Vec3 dv = g.at(i, std::min(j + 1, g.nj - 1)) - g.at(i, std::max(j - 1, 0));
  const Vec3 c = du.cross(dv);
  // A collapsed row (a triangle's head) or parallel grid lines: |du x dv| << |du| |dv|.
  if (!(du.norm() > 0.0 && dv.norm() > 0.0 && c.norm() > 1e-9 * du.norm() * dv.norm())) return false;
  const Vec3 eu = du.normalized();
  const Vec3 n = c.normalized();
  f.col(0) = eu;
  f.col(1) = n.cross(eu);
  f.col(2) = n;
  return f.allFinite();
}

}  // namespace

std::vector<Vec3> carry_deflection(const StructuredGrid& old_mould, const StructuredGrid& old_current,
                                   const StructuredGrid& new_mould) {
  auto same = [&](const StructuredGrid& g) {
    return g.ni == new_mould.ni && g.nj == new_mould.nj &&
           g.points_gff_m.size() == static_cast<size_t>(g.ni) * static_cast<size_t>(g.nj);
  };
  if (!same(old_mould) || !same(old_current) || !same(new_mould) || new_mould.ni < 2 || new_mould.nj < 2)
    throw std::invalid_argument("carry_deflection: grids of " + std::to_string(old_mould.ni) + " x " +
                                std::to_string(old_mould.nj) + ", " + std::to_string(old_current.ni) + " x " +
                                std::to_string(old_current.nj) + " and " + std::to_string(new_mould.ni) +
                                " x " + std::to_string(new_mould.nj) +
                                " nodes: they must be equal and at least 2 x 2");
  std::vector<Vec3> out(new_mould.points_gff_m.size());
  for (int j = 0; j < new_mould.nj; ++j)
    for (int i = 0; i < new_mould.ni; ++i) {
      const Vec3 d = old_current.at(i, j) - old_mould.at(i, j);
      Eigen::Matrix3d f_old, f_new;
      const bool ok = local_frame(old_mould, i, j, f_old) && local_frame(new_mould, i, j, f_new);
      out[static_cast<size_t>(j * new_mould.ni + i)] =
          new_mould.at(i, j) + (ok ? Vec3(f_new * (f_old.transpose() * d)) : d);
    }
  return out;
}

}  // namespace telltale::coupling
