// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodies/body_mesh.h"

#include <cmath>
#include <map>
#include <sstream>
#include <unordered_map>

#include <Eigen/Geometry>

namespace telltale::bodies {
namespace {

// Twice the vector area of a panel (a triangle, or a quad by its diagonals).
Vec3 twice_vector_area(const BodyMesh& m, const std::array<int, 4>& p) {
  const auto& x = m.vertices_gff_m;
  if (p[3] < 0) return (x[size_t(p[1])] - x[size_t(p[0])]).cross(x[size_t(p[2])] - x[size_t(p[0])]);
  return (x[size_t(p[2])] - x[size_t(p[0])]).cross(x[size_t(p[3])] - x[size_t(p[1])]);
}

// Vertex merging on a hash of cells of size tol: a point is compared with the points of
// the 27 cells around it, so two points closer than tol always meet.
class VertexMerger {
 public:
  VertexMerger(BodyMesh& mesh, double tol) : mesh_(mesh), tol_(tol) {
    for (size_t i = 0; i < mesh.vertices_gff_m.size(); ++i) insert_new(mesh.vertices_gff_m[i], int(i));
  }
  int index_of(const Vec3& x) {
    const auto c = cell(x);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(key(c[0] + dx, c[1] + dy, c[2] + dz));
          if (it == cells_.end()) continue;
          for (int k : it->second)
            if ((mesh_.vertices_gff_m[size_t(k)] - x).norm() <= tol_) return k;
        }
    mesh_.vertices_gff_m.push_back(x);
    const int k = int(mesh_.vertices_gff_m.size()) - 1;
    insert_new(x, k);
    return k;
  }

 private:
  std::array<long, 3> cell(const Vec3& x) const {
    return {long(std::floor(x.x() / tol_)), long(std::floor(x.y() / tol_)), long(std::floor(x.z() / tol_))};
  }
  static std::string key(long a, long b, long c) {
    return std::to_string(a) + ',' + std::to_string(b) + ',' + std::to_string(c);
  }
  void insert_new(const Vec3& x, int k) {
    const auto c = cell(x);
    cells_[key(c[0], c[1], c[2])].push_back(k);
  }
  BodyMesh& mesh_;
  double tol_;
  std::unordered_map<std::string, std::vector<int>> cells_;
};

}  // namespace

void append_grid(BodyMesh& mesh, const StructuredGrid& grid, double tol_m, bool flip) {
  VertexMerger merger(mesh, tol_m);
  std::vector<int> id(grid.points_gff_m.size());
  for (size_t k = 0; k < id.size(); ++k) id[k] = merger.index_of(grid.points_gff_m[k]);
  for (int j = 0; j + 1 < grid.nj; ++j)
    for (int i = 0; i + 1 < grid.ni; ++i) {
      std::array<int, 4> c = {id[size_t(j * grid.ni + i)], id[size_t(j * grid.ni + i + 1)],
                              id[size_t((j + 1) * grid.ni + i + 1)], id[size_t((j + 1) * grid.ni + i)]};
      if (flip) std::swap(c[1], c[3]);
      std::array<int, 4> p = {-1, -1, -1, -1};
      int n = 0;
      for (int k = 0; k < 4; ++k)  // drop repeated corners (cyclically)
        if (c[size_t(k)] != c[size_t((k + 3) % 4)]) p[size_t(n++)] = c[size_t(k)];
      if (n == 3 || n == 4) mesh.panels.push_back(p);
    }
}

double BodyMesh::volume_m3() const {
  // Each panel as the triangles (0,1,2) and (0,2,3): a closed triangulated surface, for
  // which sum (z at the triangle centroid) n_z dS is exact.
  double v = 0.0;
  for (const auto& p : panels)
    for (int t = 0; t + 2 < corner_count(p); ++t) {
      const Vec3& a = vertices_gff_m[size_t(p[0])];
      const Vec3& b = vertices_gff_m[size_t(p[size_t(t + 1)])];
      const Vec3& c = vertices_gff_m[size_t(p[size_t(t + 2)])];
      v += 0.5 * (b - a).cross(c - a).z() * (a.z() + b.z() + c.z()) / 3.0;
    }
  return v;
}

double BodyMesh::area_m2() const {
  double a = 0.0;
  for (const auto& p : panels) a += 0.5 * twice_vector_area(*this, p).norm();
  return a;
}

void BodyMesh::validate(Validator& v) const {
  const int nv = int(vertices_gff_m.size());
  v.require(!panels.empty(), "body '" + name + "': panels is empty, violated constraint: at least 1 panel");
  std::map<std::pair<int, int>, int> edges;  // directed edge -> count
  double scale = 0.0;
  for (const auto& x : vertices_gff_m) scale = std::max(scale, x.norm());
  const double z_tol = 1e-9 * std::max(scale, 1.0);
  for (size_t i = 0; i < panels.size(); ++i) {
    const auto& p = panels[i];
    const int n = corner_count(p);
    bool ok = true;
    for (int k = 0; k < n; ++k) ok = ok && p[size_t(k)] >= 0 && p[size_t(k)] < nv;
    if (!ok) {
      v.require(false, "body '" + name + "': panel " + std::to_string(i) +
                           " has a vertex index outside [0, " + std::to_string(nv) + ")");
      continue;
    }
    const double a = 0.5 * twice_vector_area(*this, p).norm();
    if (!(a > 1e-14 * std::max(scale * scale, 1.0)))
      v.require(false, "body '" + name + "': panel " + std::to_string(i) + " area = " + std::to_string(a) +
                           " m^2, violated constraint: area > 0");
    for (int k = 0; k < n; ++k) ++edges[{p[size_t(k)], p[size_t((k + 1) % n)]}];
    if (mirror_z0)
      for (int k = 0; k < n; ++k)
        if (vertices_gff_m[size_t(p[size_t(k)])].z() < -z_tol)
          v.require(false, "body '" + name + "': panel " + std::to_string(i) +
                               " has a vertex below Z = 0, violated constraint: z >= 0 on a mirrored body");
  }
  int open = 0, bad = 0;
  for (const auto& [e, count] : edges) {
    const auto back = edges.find({e.second, e.first});
    const int reverse = back == edges.end() ? 0 : back->second;
    if (count == 1 && reverse == 1) continue;
    const bool on_mirror = mirror_z0 && reverse == 0 && count == 1 &&
                           std::abs(vertices_gff_m[size_t(e.first)].z()) <= z_tol &&
                           std::abs(vertices_gff_m[size_t(e.second)].z()) <= z_tol;
    if (on_mirror) continue;
    (reverse == 0 && count == 1) ? ++open : ++bad;
  }
  if (open > 0)
    v.require(false, "body '" + name + "': " + std::to_string(open) +
                         " open edges, violated constraint: a closed surface (open edges only on Z = 0 "
                         "when mirror_z0)");
  if (bad > 0)
    v.require(false, "body '" + name + "': " + std::to_string(bad) +
                         " edges used twice in one direction or by more than two panels, violated "
                         "constraint: consistent orientation");
  if (v.ok()) {
    const double vol = volume_m3();
    if (!(vol > 0.0)) {
      std::ostringstream os;
      os << "body '" << name << "': enclosed volume = " << vol
         << " m^3, violated constraint: volume > 0 (normals point outward)";
      v.require(false, os.str());
    }
  }
}

}  // namespace telltale::bodies
