// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodies/panel.h"

#include <map>

#include <Eigen/Geometry>

namespace telltale::bodies {
namespace {

Panel make_panel(const BodyMesh& mesh, const std::array<int, 4>& p) {
  Panel out;
  out.corners = BodyMesh::corner_count(p);
  std::array<Vec3, 4> x;
  for (int k = 0; k < out.corners; ++k) x[size_t(k)] = mesh.vertices_gff_m[size_t(p[size_t(k)])];
  // Vector area: (x2 - x0) x (x3 - x1) / 2 for a quad (exact for a non-planar one too).
  const Vec3 a2 =
      out.corners == 3 ? Vec3((x[1] - x[0]).cross(x[2] - x[0])) : Vec3((x[2] - x[0]).cross(x[3] - x[1]));
  out.normal = a2.normalized();
  // Area centroid of the triangles of both diagonal splits, (0,1,2)+(0,2,3) and
  // (1,2,3)+(1,3,0): independent of which corner comes first, so a mirror-symmetric mesh
  // keeps symmetric centroids even where its quads are not planar.
  Vec3 c = Vec3::Zero();
  double w = 0.0;
  const int splits = out.corners == 4 ? 2 : 1;
  for (int s = 0; s < splits; ++s)
    for (int t = 0; t + 2 < out.corners; ++t) {
      const Vec3& a = x[size_t(s)];
      const Vec3& b = x[size_t((s + t + 1) % out.corners)];
      const Vec3& d = x[size_t((s + t + 2) % out.corners)];
      const double at = 0.5 * (b - a).cross(d - a).dot(out.normal);
      c += at * (a + b + d) / 3.0;
      w += at;
    }
  out.centroid_gff_m = c / w;
  out.e1 = (x[1] - x[0] - (x[1] - x[0]).dot(out.normal) * out.normal).normalized();
  out.e2 = out.normal.cross(out.e1);
  double area2 = 0.0;  // the projected polygon's area (shoelace)
  for (int k = 0; k < out.corners; ++k) {
    const Vec3 d = x[size_t(k)] - out.centroid_gff_m;
    out.local_m[size_t(k)] = {d.dot(out.e1), d.dot(out.e2)};
  }
  for (int k = 0; k < out.corners; ++k) {
    const auto& a = out.local_m[size_t(k)];
    const auto& b = out.local_m[size_t((k + 1) % out.corners)];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  out.area_m2 = 0.5 * area2;
  for (int i = 0; i < out.corners; ++i)
    for (int j = i + 1; j < out.corners; ++j)
      out.diameter_m = std::max(out.diameter_m, (x[size_t(i)] - x[size_t(j)]).norm());
  return out;
}

}  // namespace

std::vector<Panel> make_panels(const BodyMesh& mesh) {
  std::vector<Panel> out;
  out.reserve(mesh.panels.size());
  for (const auto& p : mesh.panels) out.push_back(make_panel(mesh, p));
  return out;
}

std::vector<std::vector<int>> edge_neighbours(const BodyMesh& mesh) {
  std::map<std::pair<int, int>, int> owner;  // directed edge -> panel
  for (size_t i = 0; i < mesh.panels.size(); ++i) {
    const auto& p = mesh.panels[i];
    const int n = BodyMesh::corner_count(p);
    for (int k = 0; k < n; ++k) owner[{p[size_t(k)], p[size_t((k + 1) % n)]}] = int(i);
  }
  std::vector<std::vector<int>> out(mesh.panels.size());
  for (size_t i = 0; i < mesh.panels.size(); ++i) {
    const auto& p = mesh.panels[i];
    const int n = BodyMesh::corner_count(p);
    for (int k = 0; k < n; ++k) {
      const auto it = owner.find({p[size_t((k + 1) % n)], p[size_t(k)]});
      out[i].push_back(it != owner.end() ? it->second : -1);
    }
  }
  return out;
}

}  // namespace telltale::bodies
