// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodies/body_solver.h"

#include <omp.h>

#include <cmath>

#include "bodies/surface_gradient.h"
#include "core/run.h"

namespace telltale::bodies {
namespace {

std::vector<int> sizes_of(const std::vector<BodyMesh>& meshes) {
  std::vector<int> s;
  for (const auto& m : meshes) s.push_back(m.panel_count());
  return s;
}

int team(int threads) {
  return threads > 0 ? threads : omp_get_max_threads();
}

}  // namespace

void BodySolverOptions::validate(Validator& v) const {
  v.in_range("bodies.influence.far_ratio", influence.far_ratio, 2.0, 1e12);
  v.in_range("bodies.preconditioner_group", double(preconditioner_group), 1.0, 1e6);
  v.in_range("bodies.threads", double(threads), 0.0, 1024.0);
  gmres.validate(v);
}

BodySolver::BodySolver(std::vector<BodyMesh> meshes, const BodySolverOptions& options)
    : meshes_(std::move(meshes)), opt_(options), doublet_(sizes_of(meshes_)), source_(sizes_of(meshes_)) {
  Validator v;
  opt_.validate(v);
  v.require(!meshes_.empty(), "bodies: no mesh, violated constraint: at least one body");
  for (const auto& m : meshes_) {
    m.validate(v);
    double z_min = 0.0;
    for (const auto& x : m.vertices_gff_m) z_min = std::min(z_min, x.z());
    v.require(!opt_.mirror_z0 || z_min >= -1e-9 * std::max(1.0, m.area_m2()),
              "body '" + m.name + "': lowest z = " + std::to_string(z_min) +
                  " m, violated constraint: z >= 0 with bodies.mirror_z0 (a body may not cross its image)");
    v.require(!m.mirror_z0 || opt_.mirror_z0, "body '" + m.name +
                                                  "': mirror_z0 = true, violated constraint: the solver's "
                                                  "bodies.mirror_z0 = true for a body open on Z = 0");
  }
  v.throw_if_any();
  for (const auto& m : meshes_) {
    panels_.push_back(make_panels(m));
    neighbours_.push_back(edge_neighbours(m));
  }
  assemble();
  std::vector<int> groups(meshes_.size(), opt_.preconditioner_group);
  preconditioner_ = std::make_unique<BlockPreconditioner>(doublet_, groups);
}

// Row j of block (r, c): the potentials at the centroid of panel j of body r, just
// inside, of every panel of body c (and its image).
void BodySolver::assemble() {
  const bool mirror = opt_.mirror_z0;
  const CancellationToken* stop = active_cancel_token();  // the team does not share the thread_local
  for (int r = 0; r < body_count(); ++r)
    for (int c = 0; c < body_count(); ++c) {
      const auto& rows = panels_[size_t(r)];
      const auto& cols = panels_[size_t(c)];
      Eigen::MatrixXd D(rows.size(), cols.size()), S(rows.size(), cols.size());
#pragma omp parallel for schedule(dynamic, 8) num_threads(team(opt_.threads))
      for (long j = 0; j < long(rows.size()); ++j) {
        if (stop != nullptr && stop->cancel_requested()) continue;  // the blocks are dropped below
        const Vec3& x = rows[size_t(j)].centroid_gff_m;
        for (size_t k = 0; k < cols.size(); ++k) {
          const bool self = r == c && size_t(j) == k;
          PotentialInfluence f = potential_influence(cols[k], x, opt_.influence, self);
          if (mirror) {  // the image of panel k at x = panel k at the image of x
            const PotentialInfluence g = potential_influence(cols[k], mirrored(x), opt_.influence);
            f.source += g.source;
            f.doublet += g.doublet;
          }
          D(j, Eigen::Index(k)) = f.doublet;
          S(j, Eigen::Index(k)) = f.source;
        }
      }
      throw_if_cancelled("bodies' influence assembly");
      doublet_.set_block(r, c, std::move(D));
      source_.set_block(r, c, std::move(S));
    }
}

BodySolution BodySolver::solve(const Vec3& onset, const std::vector<std::vector<double>>& vn) const {
  Validator v;
  v.positive("bodies.onset speed", onset.norm(), " m/s");
  v.require(!opt_.mirror_z0 || std::abs(onset.z()) <= 1e-12 * onset.norm(),
            "bodies.onset.z = " + std::to_string(onset.z()) +
                " m/s, violated constraint: onset.z = 0 with the mirror Z = 0 (a horizontal wind)");
  v.require(vn.empty() || int(vn.size()) == body_count(),
            "bodies.normal_velocity: " + std::to_string(vn.size()) +
                " bodies, violated constraint: " + std::to_string(body_count()));
  for (size_t b = 0; b < vn.size(); ++b)
    v.require(int(vn[b].size()) == meshes_[b].panel_count(),
              "bodies.normal_velocity[" + std::to_string(b) + "]: " + std::to_string(vn[b].size()) +
                  " panels, violated constraint: " + std::to_string(meshes_[b].panel_count()));
  v.throw_if_any();
  BodySolution out;
  out.onset_gff_mps = onset;
  Eigen::VectorXd sigma(doublet_.size());
  std::vector<std::vector<double>> sig(meshes_.size()), vnb(meshes_.size());
  for (int b = 0; b < body_count(); ++b) {
    vnb[size_t(b)] = vn.empty() ? std::vector<double>(panels_[size_t(b)].size(), 0.0) : vn[size_t(b)];
    for (size_t k = 0; k < panels_[size_t(b)].size(); ++k) {
      // docs/theory.md §3, paper eq. 1 (here without the 1/4 pi, kept in the kernels)
      const double s = vnb[size_t(b)][k] - panels_[size_t(b)][k].normal.dot(onset);
      sig[size_t(b)].push_back(s);
      sigma(doublet_.offset(b) + Eigen::Index(k)) = s;
    }
  }
  const Eigen::VectorXd rhs = -source_.apply(sigma);
  Eigen::VectorXd mu = Eigen::VectorXd::Zero(rhs.size());
  out.gmres = gmres(doublet_, *preconditioner_, rhs, mu, opt_.gmres);
  for (int b = 0; b < body_count(); ++b)
    out.bodies.push_back(surface_result(b, onset, mu.segment(doublet_.offset(b), doublet_.block_size(b)),
                                        sig[size_t(b)], vnb[size_t(b)]));
  return out;
}

BodyResult BodySolver::surface_result(int b, const Vec3& onset, const Eigen::VectorXd& mu,
                                      const std::vector<double>& sigma, const std::vector<double>& vn) const {
  const auto& panels = panels_[size_t(b)];
  const auto grad = surface_gradient(panels, neighbours_[size_t(b)], mu);
  BodyResult r;
  r.sigma_mps = sigma;
  r.mu_m2ps.assign(mu.data(), mu.data() + mu.size());
  const double v2 = onset.squaredNorm();
  for (size_t k = 0; k < panels.size(); ++k) {
    const Vec3& n = panels[k].normal;
    const Vec3 vel = onset - n.dot(onset) * n + grad[k] + vn[k] * n;
    r.velocity_gff_mps.push_back(vel);
    r.cp.push_back(1.0 - vel.squaredNorm() / v2);
  }
  return r;
}

Vec3 BodySolver::perturbation_velocity(const BodySolution& s, const Vec3& x) const {
  Vec3 v = Vec3::Zero();
  for (int b = 0; b < body_count(); ++b)
    for (size_t k = 0; k < panels_[size_t(b)].size(); ++k) {
      const auto& p = panels_[size_t(b)][k];
      const double mu = s.bodies[size_t(b)].mu_m2ps[k], sigma = s.bodies[size_t(b)].sigma_mps[k];
      const VelocityInfluence f = velocity_influence(p, x, opt_.influence);
      v += mu * f.doublet + sigma * f.source;
      if (opt_.mirror_z0) {
        const VelocityInfluence g = velocity_influence(p, mirrored(x), opt_.influence);
        v += mirrored(mu * g.doublet + sigma * g.source);
      }
    }
  return v;
}

double BodySolver::perturbation_potential(const BodySolution& s, const Vec3& x) const {
  double phi = 0.0;
  for (int b = 0; b < body_count(); ++b)
    for (size_t k = 0; k < panels_[size_t(b)].size(); ++k) {
      const auto& p = panels_[size_t(b)][k];
      const double mu = s.bodies[size_t(b)].mu_m2ps[k], sigma = s.bodies[size_t(b)].sigma_mps[k];
      PotentialInfluence f = potential_influence(p, x, opt_.influence);
      if (opt_.mirror_z0) {
        const PotentialInfluence g = potential_influence(p, mirrored(x), opt_.influence);
        f.source += g.source;
        f.doublet += g.doublet;
      }
      phi += mu * f.doublet + sigma * f.source;
    }
  return phi;
}

}  // namespace telltale::bodies
