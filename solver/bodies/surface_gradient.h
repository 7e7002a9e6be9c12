// SPDX-License-Identifier: GPL-3.0-or-later
// Gradient along the surface of a panel-wise constant quantity (the doublet mu, which is
// the perturbation potential on the surface: docs/theory.md §3, VSAERO's surface
// velocity by differences of mu across neighbouring panels).
#pragma once
#include <vector>

#include <Eigen/Core>

#include "bodies/panel.h"

namespace telltale::bodies {

/// For each panel, the least-squares gradient in its plane of the values at the
/// centroids of its edge neighbours (differences projected on (e1, e2)); with symmetric
/// neighbours this is the central difference, second order on a smooth mesh. A -1
/// neighbour (open edge on the mirror Z = 0) is the panel's own image: same value,
/// mirrored centroid.
std::vector<Vec3> surface_gradient(const std::vector<Panel>& panels,
                                   const std::vector<std::vector<int>>& neighbours,
                                   const Eigen::Ref<const Eigen::VectorXd>& value);

}  // namespace telltale::bodies
