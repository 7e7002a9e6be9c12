// SPDX-License-Identifier: GPL-3.0-or-later
// Panel meshes of thick bodies (mast, hull, test bodies): quadrilaterals, triangles where
// a mesh closes (poles, stem). docs/theory.md §2-3: the calm water Z = 0 is a mirror, so a
// body touching it is meshed above the water only and left open along Z = 0.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "core/types.h"
#include "core/validation.h"

namespace telltale::bodies {

/// A body surface. Each panel lists 4 vertex indices (the 4th is -1 for a triangle),
/// counter-clockwise seen from outside, so (v1 - v0) x (v2 - v0) points out of the body.
struct BodyMesh {
  std::string name;
  std::vector<Vec3> vertices_gff_m;
  std::vector<std::array<int, 4>> panels;
  /// The mesh is the part above Z = 0 of a body closed by its mirror image: edges on
  /// Z = 0 may stay open, and every singularity gets an image (docs/theory.md §1).
  bool mirror_z0 = false;

  int panel_count() const { return static_cast<int>(panels.size()); }
  static int corner_count(const std::array<int, 4>& p) { return p[3] < 0 ? 3 : 4; }

  /// Closed (every edge shared by two panels in opposite directions, or on Z = 0 when
  /// mirror_z0), no degenerate panel, indices in range, positive enclosed volume
  /// (outward normals), nothing below Z = 0 when mirror_z0. Messages name the panel.
  void validate(Validator& v) const;
  /// Enclosed volume [m^3] by the divergence theorem, V = sum z n_z dS; with mirror_z0
  /// the open part on Z = 0 adds nothing (z = 0 there), so this is the volume above water.
  double volume_m3() const;
  /// Total wetted area [m^2] of the panels (images not counted).
  double area_m2() const;
};

/// Builds a mesh from a structured (ni x nj) grid of points, i-fastest, panel (i, j) with
/// corners (i, j), (i+1, j), (i+1, j+1), (i, j+1). Coincident points (within tol_m) are
/// merged; a panel left with 3 distinct corners becomes a triangle, with fewer it is
/// dropped (the poles of a sphere, the stem of a hull); a closed seam (last column equal
/// to the first) is merged the same way. Appends to `mesh`, merging with its existing
/// vertices too. `flip` reverses the corner order (the other side out).
void append_grid(BodyMesh& mesh, const StructuredGrid& grid, double tol_m, bool flip = false);

}  // namespace telltale::bodies
