// SPDX-License-Identifier: GPL-3.0-or-later
// Flat panels of a body mesh (docs/theory.md §3): each quadrilateral is projected on its
// mean plane (Hess & Smith 1967; the flat-panel form of VSAERO, NASA CR-4023 §3), with a
// local frame (e1, e2, n) at the area centroid.
#pragma once
#include <array>
#include <vector>

#include <Eigen/Core>

#include "bodies/body_mesh.h"

namespace telltale::bodies {

struct Panel {
  Vec3 centroid_gff_m = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  ///< unit, outward
  Vec3 e1 = Vec3::UnitX();      ///< unit, in the plane
  Vec3 e2 = Vec3::UnitY();      ///< n x e1
  double area_m2 = 0.0;
  double diameter_m = 0.0;  ///< the largest corner-to-corner distance
  int corners = 4;          ///< 3 or 4
  /// Corners projected on the plane, in (e1, e2) about the centroid, counter-clockwise
  /// seen from +n.
  std::array<Eigen::Vector2d, 4> local_m{};
};

/// The flat panels of a mesh (one per mesh panel, same order).
std::vector<Panel> make_panels(const BodyMesh& mesh);

/// For each panel, the panels sharing an edge with it; -1 marks an open edge on Z = 0 of a
/// mirrored mesh, whose neighbour is the panel's own image.
std::vector<std::vector<int>> edge_neighbours(const BodyMesh& mesh);

/// Mirror image of a point in Z = 0.
inline Vec3 mirrored(const Vec3& x) {
  return {x.x(), x.y(), -x.z()};
}

}  // namespace telltale::bodies
