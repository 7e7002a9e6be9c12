// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: node forces and the analytic tangent stiffness K = -dF/dx of the cord network
// (paper eq. 10), the follower pressure (Figure 7), battens, springs and weight.
#pragma once
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "structure/detail/model.h"

namespace telltale::structure {

struct AssemblyOptions {
  bool tangent = true;
  bool follower_stiffness = true;
  double slack_stiffness_fraction = 1e-6;
  double load_factor = 1.0;
};

struct Assembly {
  Eigen::VectorXd force_N;                       ///< 3 x nodes: external + internal force at every node
  Eigen::VectorXd external_N;                    ///< 3 x nodes: applied loads only (for scaling)
  std::vector<Eigen::Triplet<double>> triplets;  ///< K = -dF/dx on free dofs (3 x free index)
  double max_strain = 0.0;
};

/// Paper eq. 10: T = AE (1 - PR eps) eps for eps > 0, else 0. `dT` receives dT/deps.
double cord_tension_N(double strength_N, double poisson_ratio, double strain, double* dT = nullptr);

void assemble(const Model& m, const std::vector<Vec3>& x, const NodeLoads& loads, const AssemblyOptions& opt,
              Assembly& out);

/// Free-dof residual (force at free nodes) of an assembly.
Eigen::VectorXd free_residual(const Model& m, const Assembly& a);

}  // namespace telltale::structure
