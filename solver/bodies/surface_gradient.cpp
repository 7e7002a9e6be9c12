// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodies/surface_gradient.h"

#include <Eigen/Dense>

namespace telltale::bodies {

std::vector<Vec3> surface_gradient(const std::vector<Panel>& panels,
                                   const std::vector<std::vector<int>>& neighbours,
                                   const Eigen::Ref<const Eigen::VectorXd>& value) {
  std::vector<Vec3> out(panels.size(), Vec3::Zero());
  for (size_t i = 0; i < panels.size(); ++i) {
    const Panel& p = panels[i];
    Eigen::Matrix2d ata = Eigen::Matrix2d::Zero();
    Eigen::Vector2d atb = Eigen::Vector2d::Zero();
    for (int j : neighbours[i]) {
      const Vec3 cj = j >= 0 ? panels[size_t(j)].centroid_gff_m : mirrored(p.centroid_gff_m);
      const double dv = j >= 0 ? value(j) - value(Eigen::Index(i)) : 0.0;
      const Vec3 d = cj - p.centroid_gff_m;
      const Eigen::Vector2d row(d.dot(p.e1), d.dot(p.e2));
      if (row.squaredNorm() == 0.0) continue;  // an image in the panel's own plane normal
      ata += row * row.transpose();
      atb += row * dv;
    }
    const Eigen::Vector2d g = ata.ldlt().solve(atb);
    out[i] = g.x() * p.e1 + g.y() * p.e2;
  }
  return out;
}

}  // namespace telltale::bodies
