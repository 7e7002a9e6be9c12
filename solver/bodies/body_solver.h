// SPDX-License-Identifier: GPL-3.0-or-later
// Thick bodies by the internal Dirichlet method (docs/theory.md §3; VSAERO, NASA
// CR-4023 §3): on every panel a constant source sigma = V_N - n.V_onset (V_N a prescribed
// transpiration, zero on a solid wall) and a constant doublet mu, with mu fixed by
// "zero perturbation potential inside the body" at each panel's centroid:
//   sum_k mu_k D_jk = -sum_k sigma_k S_jk,   D_jj = -1/2.
// Outside, the perturbation potential on the surface is mu, so the surface velocity is
// the onset's tangential part plus grad mu along the surface, plus V_N n.
#pragma once
#include <memory>
#include <vector>

#include "bodies/block_system.h"
#include "bodies/influence.h"

namespace telltale::bodies {

struct BodySolverOptions {
  InfluenceOptions influence;
  GmresOptions gmres;
  /// Block-Jacobi group (panels, consecutive in the mesh) of the body preconditioner.
  int preconditioner_group = 32;
  /// Z = 0 is a mirror (docs/theory.md §1): every panel has an image.
  bool mirror_z0 = false;
  int threads = 0;  ///< OpenMP team for the assembly (0: the OpenMP default)
  void validate(Validator& v) const;
};

/// Results on one body, per panel.
struct BodyResult {
  std::vector<double> sigma_mps;       ///< source strength
  std::vector<double> mu_m2ps;         ///< doublet strength = perturbation potential outside
  std::vector<Vec3> velocity_gff_mps;  ///< total surface velocity at the centroid
  std::vector<double> cp;              ///< 1 - (V / V_ref)^2, V_ref = |onset| (uniform onset)
};

struct BodySolution {
  std::vector<BodyResult> bodies;
  GmresSummary gmres;
  Vec3 onset_gff_mps = Vec3::Zero();
};

class BodySolver {
 public:
  /// Validates the meshes and options (ValidationError) and assembles the influence
  /// blocks body-by-body: the doublet operator and the source matrices.
  BodySolver(std::vector<BodyMesh> meshes, const BodySolverOptions& options);

  /// Uniform onset flow; `normal_velocity_mps[b][k]` (optional) is the prescribed
  /// transpiration V_N of panel k of body b (outflow positive).
  BodySolution solve(const Vec3& onset_gff_mps,
                     const std::vector<std::vector<double>>& normal_velocity_mps = {}) const;

  /// Perturbation velocity [m/s] and potential [m^2/s] of all singularities (and
  /// images) at a point off the surfaces.
  Vec3 perturbation_velocity(const BodySolution& s, const Vec3& point_gff_m) const;
  double perturbation_potential(const BodySolution& s, const Vec3& point_gff_m) const;

  int body_count() const { return int(meshes_.size()); }
  const BodyMesh& mesh(int b) const { return meshes_[size_t(b)]; }
  const std::vector<Panel>& panels(int b) const { return panels_[size_t(b)]; }
  const BlockOperator& doublet_operator() const { return doublet_; }
  const BlockOperator& source_operator() const { return source_; }
  const std::vector<std::vector<int>>& neighbours(int b) const { return neighbours_[size_t(b)]; }

 private:
  void assemble();
  BodyResult surface_result(int b, const Vec3& onset, const Eigen::VectorXd& mu,
                            const std::vector<double>& sigma, const std::vector<double>& vn) const;

  std::vector<BodyMesh> meshes_;
  std::vector<std::vector<Panel>> panels_;
  std::vector<std::vector<std::vector<int>>> neighbours_;
  BodySolverOptions opt_;
  BlockOperator doublet_;  ///< D: potential inside at panel j per unit mu_k
  BlockOperator source_;   ///< S: the same per unit sigma_k
  std::unique_ptr<BlockPreconditioner> preconditioner_;
};

}  // namespace telltale::bodies
