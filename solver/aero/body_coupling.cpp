// SPDX-License-Identifier: GPL-3.0-or-later
// Bodies beside the sails: the mixed Neumann/Dirichlet system (aero/detail/body_coupling.h,
// docs/bodies.md).
#include "aero/detail/body_coupling.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "aero/detail/biot_savart.h"
#include "bodies/influence.h"
#include "bodies/loads.h"
#include "bodies/panel.h"
#include "bodies/surface_gradient.h"
#include "core/run.h"
#include "core/validation.h"

namespace telltale::aero {

const BodySnapshot* StepResult::body(ComponentId id) const {
  for (const BodySnapshot& b : bodies)
    if (b.component == id) return &b;
  return nullptr;
}

namespace {

// Van Oosterom & Strackee: tan(Omega/2) = r1.(r2 x r3) / (r1 r2 r3 + (r1.r2) r3 + ...),
// r_i = corner - p; positive when p sees the corners clockwise, i.e. p on the side
// opposite to (c1 - c0) x (c2 - c0).
double vos(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double num = a.dot(b.cross(c));
  const double den = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(num, den);
}

constexpr double kInv4Pi = 0.25 / M_PI;

// Where a cancel inside set_matrix is reported (core/run.h, CancelledError).
constexpr const char* kAssembly = "aero sail-body coupling assembly";

void ring_corners(const RingGrid& g, int r, Vec3 c[4]) {
  const int i = r % (g.nvi - 1), j = r / (g.nvi - 1);
  c[0] = g.at(i, j);
  c[1] = g.at(i + 1, j);
  c[2] = g.at(i + 1, j + 1);
  c[3] = g.at(i, j + 1);
}

}  // namespace

double ring_potential(const Vec3 c[4], const Vec3& p, double far_ratio) {
  const Vec3 centre = 0.25 * (c[0] + c[1] + c[2] + c[3]);
  const double d = std::max((c[2] - c[0]).norm(), (c[3] - c[1]).norm());
  const Vec3 r = p - centre;
  const double rn = r.norm();
  if (rn > far_ratio * d) {  // point dipole of the vector area (a doublet sheet of strength -1)
    const Vec3 area = 0.5 * (c[2] - c[0]).cross(c[3] - c[1]);
    return -kInv4Pi * area.dot(r) / (rn * rn * rn);
  }
  // The solid angle seen from the normal's side is -vos(...); the potential of the ring
  // (doublet -Gamma on the normal's side convention, docs/bodies.md) is -Omega/(4 pi).
  const Vec3 a = c[0] - p, b = c[1] - p, e = c[2] - p, f = c[3] - p;
  return kInv4Pi * (vos(a, b, e) + vos(a, e, f));
}

BodyCoupling::BodyCoupling(const Configuration& config, const Options& opt) : opt_(opt) {
  std::vector<bodies::BodyMesh> meshes;
  for (const Component& c : config.components())
    if (c.kind == ComponentKind::kBody) {
      ids_.push_back(c.id);
      names_.push_back(c.name);
      meshes_.push_back(std::make_shared<const bodies::BodyMesh>(c.body));
      meshes.push_back(c.body);
    } else {
      sail_block_sizes_.push_back(0);  // set by set_matrix
    }
  bodies::BodySolverOptions bo;
  bo.mirror_z0 = opt.mirror;
  bo.threads = opt.threads;
  solver_ = std::make_unique<bodies::BodySolver>(std::move(meshes), bo);
  for (int b = 0; b < body_count(); ++b) {
    Box box{Vec3::Constant(std::numeric_limits<double>::max()),
            Vec3::Constant(-std::numeric_limits<double>::max())};
    for (const Vec3& x : solver_->mesh(b).vertices_gff_m) {
      box.lo = box.lo.cwiseMin(x);
      box.hi = box.hi.cwiseMax(x);
    }
    boxes_.push_back(box);
    body_unknowns_ += solver_->mesh(b).panel_count();
  }
  mu_ = Eigen::VectorXd::Zero(body_unknowns_);
  mu_prev_ = mu_;
  sigma_ = mu_;
  sigma_onset_ = mu_;
  vn_ = mu_;
}

int BodyCoupling::body_index(ComponentId id) const {
  for (size_t b = 0; b < ids_.size(); ++b)
    if (ids_[b] == id) return int(b);
  return -1;
}

void BodyCoupling::set_transpiration(int b, const std::vector<double>& vn) {
  const bodies::BlockOperator& D = solver_->doublet_operator();
  for (size_t k = 0; k < vn.size(); ++k) vn_(D.offset(b) + Eigen::Index(k)) = vn[k];
  sigma_ = sigma_onset_ + vn_;
}

void BodyCoupling::set_onset(const wind::OnsetFlow& onset) {
  const bodies::BlockOperator& D = solver_->doublet_operator();
  for (int b = 0; b < body_count(); ++b) {
    const auto& panels = solver_->panels(b);
    for (size_t k = 0; k < panels.size(); ++k)  // docs/bodies.md: sigma = V_N - n.V_onset, V_N = 0
      sigma_onset_(D.offset(b) + Eigen::Index(k)) =
          -panels[k].normal.dot(onset.apparent_velocity_gff_mps(panels[k].centroid_gff_m.z()));
  }
  sigma_ = sigma_onset_ + vn_;
}

void BodyCoupling::set_matrix(Eigen::MatrixXd A, const SystemLayout& layout,
                              const std::vector<SurfaceLattice>& surfaces, const std::vector<Wake>& wakes) {
  sail_unknowns_ = layout.unknowns;
  Validator v;  // a sail panel inside a body has no flow to meet its condition in
  for (const auto& blk : layout.blocks) {
    const SurfaceLattice& L = surfaces[size_t(blk.component)];
    for (size_t p = 0; p < L.collocation.size() && v.ok(); ++p) {
      throw_if_cancelled(kAssembly);
      v.require(!inside(L.collocation[p]),
                "aero.components[" + std::to_string(blk.component) + "]: collocation point of panel " +
                    std::to_string(p) + " lies inside a body, violated constraint: sails outside the bodies");
    }
  }
  v.throw_if_any();
  // A vortex segment of a sail's lattice (its rings and its near-wake ring) through a body.
  for (const auto& blk : layout.blocks) {
    const SurfaceLattice& L = surfaces[size_t(blk.component)];
    const RingGrid near = wakes[size_t(blk.component)].ring_grid(0, 1);
    for (const RingGrid* g : {&L.rings, &near})
      for (int sgm = 0; sgm < g->segment_count() && v.ok(); ++sgm) {
        throw_if_cancelled(kAssembly);
        Vec3 a, b;
        g->segment_ends(sgm, a, b);
        const int body = crossed_body(a, b);
        if (body < 0) continue;
        auto xyz = [](const Vec3& x) {
          char t[96];
          std::snprintf(t, sizeof t, "(%.3f, %.3f, %.3f)", x.x(), x.y(), x.z());
          return std::string(t);
        };
        v.require(false, "aero.components[" + std::to_string(blk.component) +
                             "]: " + (g == &L.rings ? "vortex segment " : "near-wake segment ") +
                             std::to_string(sgm) + " from " + xyz(a) + " to " + xyz(b) + " crosses body '" +
                             names_[size_t(body)] +
                             "', violated constraint: sails' vortex lattice outside the bodies");
      }
  }
  v.throw_if_any();
  std::vector<int> sizes;
  for (const auto& blk : layout.blocks) sizes.push_back(blk.size);
  const int ns = int(sizes.size());
  const bodies::BlockOperator& D = solver_->doublet_operator();
  for (int b = 0; b < body_count(); ++b) sizes.push_back(D.block_size(b));
  // Built aside and kept only when whole: a cancel inside leaves the previous system.
  auto op = std::make_unique<bodies::BlockOperator>(sizes);
  for (int r = 0; r < ns; ++r)  // sail-sail: the sails' own matrix, cut in blocks
    for (int c = 0; c < ns; ++c)
      op->set_block(r, c,
                    A.block(layout.blocks[size_t(r)].offset, layout.blocks[size_t(c)].offset,
                            layout.blocks[size_t(r)].size, layout.blocks[size_t(c)].size));
  for (int b = 0; b < body_count(); ++b)  // body-body: the Dirichlet doublet operator
    for (int c = 0; c < body_count(); ++c) op->set_block(ns + b, ns + c, *D.block(b, c));
  const int nt = team_size(opt_.threads);
  const CancellationToken* stop = active_cancel_token();  // the team does not share the thread_local
  const bodies::InfluenceOptions io;
  for (int r = 0; r < ns; ++r) {  // sail rows, body columns: n . doublet velocity
    const SurfaceLattice& L = surfaces[size_t(layout.blocks[size_t(r)].component)];
    for (int b = 0; b < body_count(); ++b) {
      const auto& panels = solver_->panels(b);
      Eigen::MatrixXd M(layout.blocks[size_t(r)].size, Eigen::Index(panels.size()));
#pragma omp parallel for schedule(dynamic, 8) num_threads(nt) if (nt > 1)
      for (int p = 0; p < int(M.rows()); ++p) {
        if (stop != nullptr && stop->cancel_requested()) continue;  // the block is dropped below
        const Vec3& x = L.collocation[size_t(p)];
        const Vec3& n = L.normal[size_t(p)];
        for (size_t k = 0; k < panels.size(); ++k) {
          double a = n.dot(bodies::velocity_influence(panels[k], x, io).doublet);
          if (opt_.mirror)
            a += n.dot(
                bodies::mirrored(bodies::velocity_influence(panels[k], bodies::mirrored(x), io).doublet));
          M(p, Eigen::Index(k)) = a;
        }
      }
      throw_if_cancelled(kAssembly);
      op->set_block(r, ns + b, std::move(M));
    }
  }
  for (int b = 0; b < body_count(); ++b) {  // body rows, sail columns: ring potentials
    const auto& panels = solver_->panels(b);
    for (int c = 0; c < ns; ++c) {
      const auto& blk = layout.blocks[size_t(c)];
      const SurfaceLattice& L = surfaces[size_t(blk.component)];
      const RingGrid near = wakes[size_t(blk.component)].ring_grid(0, 1);
      Eigen::MatrixXd M(Eigen::Index(panels.size()), blk.size);
#pragma omp parallel for schedule(dynamic, 8) num_threads(nt) if (nt > 1)
      for (int j = 0; j < int(panels.size()); ++j) {
        if (stop != nullptr && stop->cancel_requested()) continue;  // the block is dropped below
        const Vec3& x = panels[size_t(j)].centroid_gff_m;
        const Vec3 xm = bodies::mirrored(x);
        Vec3 q[4];
        for (int r = 0; r < blk.size; ++r) {
          ring_corners(L.rings, r, q);
          M(j, r) = ring_potential(q, x) + (opt_.mirror ? ring_potential(q, xm) : 0.0);
        }
        for (int s = 0; s < L.panels_j; ++s) {  // the near-wake ring carries the TE ring's strength
          ring_corners(near, s, q);
          M(j, s * L.panels_i + L.panels_i - 1) +=
              ring_potential(q, x) + (opt_.mirror ? ring_potential(q, xm) : 0.0);
        }
      }
      throw_if_cancelled(kAssembly);
      op->set_block(ns + b, c, std::move(M));
    }
  }
  std::vector<int> groups(sizes.size());
  for (size_t k = 0; k < sizes.size(); ++k) groups[k] = sizes[k];  // each diagonal block's own LU
  auto pre = std::make_unique<bodies::BlockPreconditioner>(*op, groups);
  op_ = std::move(op);
  pre_ = std::move(pre);
}

Eigen::VectorXd BodyCoupling::solve(const Eigen::VectorXd& b_sails, const std::vector<Wake>& wakes,
                                    const Eigen::VectorXd& gamma0, int step, SolveInfo& info) {
  const int n = sail_unknowns_ + body_unknowns_;
  Eigen::VectorXd rhs(n), x(n);
  rhs.head(sail_unknowns_) = b_sails;
  // Body rows: -S sigma - phi of the known wake (ring rows 1.., images included).
  Eigen::VectorXd body_rhs = -solver_->source_operator().apply(sigma_);
  const int nt = team_size(opt_.threads);
  const CancellationToken* stop = active_cancel_token();  // the team does not share the thread_local
  for (int b = 0; b < body_count(); ++b) {
    const auto& panels = solver_->panels(b);
    const int off = solver_->doublet_operator().offset(b);
#pragma omp parallel for schedule(dynamic, 8) num_threads(nt) if (nt > 1)
    for (int j = 0; j < int(panels.size()); ++j) {
      if (stop != nullptr && stop->cancel_requested()) continue;  // the right-hand side is dropped below
      const Vec3& x = panels[size_t(j)].centroid_gff_m;
      const Vec3 xm = bodies::mirrored(x);
      double phi = 0.0;
      Vec3 q[4];
      for (const Wake& w : wakes)
        for (int k = 1; k < w.ring_rows(); ++k)
          for (int s = 0; s + 1 < w.points_per_row; ++s) {
            const double g = w.strength[size_t(k)][size_t(s)];
            if (g == 0.0) continue;
            q[0] = w.rows[size_t(k)][size_t(s)];
            q[1] = w.rows[size_t(k + 1)][size_t(s)];
            q[2] = w.rows[size_t(k + 1)][size_t(s + 1)];
            q[3] = w.rows[size_t(k)][size_t(s + 1)];
            phi += g * (ring_potential(q, x) + (opt_.mirror ? ring_potential(q, xm) : 0.0));
          }
      body_rhs(off + j) -= phi;
    }
  }
  throw_if_cancelled("aero sail-body right-hand side (the wake's potential on the bodies)");
  rhs.tail(body_unknowns_) = body_rhs;
  x.head(sail_unknowns_) = gamma0;
  x.tail(body_unknowns_) = mu_;
  bodies::GmresOptions go;
  const bodies::GmresSummary s = bodies::gmres(*op_, *pre_, rhs, x, go);
  info.iterations = s.iterations;
  info.relative_residual = s.relative_residual;
  info.refactorised = false;
  if (!s.converged())
    throw DivergenceError(step, DivergedQuantity::kRingStrength,
                          "aero: the mixed sail-body system did not converge at step " +
                              std::to_string(step) + ": " + s.message);
  mu_prev_ = mu_;
  mu_ = x.tail(body_unknowns_);
  return x.head(sail_unknowns_);
}

void BodyCoupling::add_velocity(const std::vector<Vec3>& points, std::vector<Vec3>& velocity, bool sources,
                                bool doublets) const {
  const bodies::InfluenceOptions io;
  const int nt = team_size(opt_.threads);
  const bodies::BlockOperator& D = solver_->doublet_operator();
  const CancellationToken* stop = active_cancel_token();  // the team does not share the thread_local
#pragma omp parallel for schedule(dynamic, 16) num_threads(nt) if (nt > 1)
  for (long p = 0; p < long(points.size()); ++p) {
    if (stop != nullptr && stop->cancel_requested()) continue;  // the caller's velocities are dropped
    const Vec3& x = points[size_t(p)];
    const Vec3 xm = bodies::mirrored(x);
    Vec3 v = Vec3::Zero();
    for (int b = 0; b < body_count(); ++b) {
      const auto& panels = solver_->panels(b);
      for (size_t k = 0; k < panels.size(); ++k) {
        const Eigen::Index i = D.offset(b) + Eigen::Index(k);
        const double s = sources ? sigma_(i) : 0.0, m = doublets ? mu_(i) : 0.0;
        const bodies::VelocityInfluence f = bodies::velocity_influence(panels[k], x, io);
        v += s * f.source + m * f.doublet;
        if (opt_.mirror) {
          const bodies::VelocityInfluence g = bodies::velocity_influence(panels[k], xm, io);
          v += bodies::mirrored(s * g.source + m * g.doublet);
        }
      }
    }
    velocity[size_t(p)] += v;
  }
  throw_if_cancelled("aero bodies' induced velocities");
}

void BodyCoupling::add_loads(const wind::OnsetFlow& onset, const LoadContext& ctx, StepResult& r) {
  const bodies::BlockOperator& D = solver_->doublet_operator();
  const double VR2 = ctx.V_R_mps * ctx.V_R_mps, q = ctx.q_Pa();
  Vec3 F = Vec3::Zero(), M = Vec3::Zero();
  for (int b = 0; b < body_count(); ++b) {
    const auto& panels = solver_->panels(b);
    const Eigen::VectorXd mu = mu_.segment(D.offset(b), D.block_size(b));
    const std::vector<Vec3> grad = bodies::surface_gradient(panels, solver_->neighbours(b), mu);
    BodySnapshot s;
    s.component = ids_[size_t(b)];
    s.name = names_[size_t(b)];
    s.mesh = meshes_[size_t(b)];
    for (size_t k = 0; k < panels.size(); ++k) {
      const auto& P = panels[k];
      const Eigen::Index i = D.offset(b) + Eigen::Index(k);
      const Vec3 va = onset.apparent_velocity_gff_mps(P.centroid_gff_m.z());
      const Vec3 v = va - P.normal.dot(va) * P.normal + grad[k] + vn_(i) * P.normal;
      // Unsteady Bernoulli with the total-head reference of the sails (aero/loads.cpp).
      const double cp =
          (va.squaredNorm() - v.squaredNorm()) / VR2 - 2.0 * (mu_(i) - mu_prev_(i)) / (ctx.dt_s * VR2);
      s.panel_centre_gff_m.push_back(P.centroid_gff_m);
      s.normal_gff.push_back(P.normal);
      s.panel_area_m2.push_back(P.area_m2);
      s.source_mps.push_back(sigma_(i));
      s.doublet_m2ps.push_back(mu_(i));
      s.velocity_gff_mps.push_back(v);
      s.cp.push_back(cp);
    }
    bodies::PressureLoads pl = bodies::pressure_loads(panels, s.cp, q);
    s.panel_force_gff_N = std::move(pl.panel_force_N);
    const Vec3 f_b = pl.force_N, m_b = pl.moment_Nm;
    s.loads = make_loads(f_b, m_b, ctx);
    F += f_b;
    M += m_b;
    r.bodies.push_back(std::move(s));
  }
  Loads t = make_loads(r.total.force_gff_N + F, r.total.moment_gff_Nm + M, ctx);
  t.induced_drag_trefftz_N = r.total.induced_drag_trefftz_N;
  t.CDi_trefftz = r.total.CDi_trefftz;
  t.lift_trefftz_N = r.total.lift_trefftz_N;
  t.CL_trefftz = r.total.CL_trefftz;
  r.total = t;
  if (!F.allFinite() || !M.allFinite())
    throw DivergenceError(r.step, DivergedQuantity::kForce,
                          "aero: non-finite body force at step " + std::to_string(r.step));
}

bool BodyCoupling::inside(const Vec3& x) const {
  const bodies::InfluenceOptions io;
  for (int b = 0; b < body_count(); ++b) {
    const Box& box = boxes_[size_t(b)];
    if ((x.array() < box.lo.array()).any() || (x.array() > box.hi.array()).any()) continue;
    // Sum of the unit doublets' potentials: -1 inside a closed surface, 0 outside.
    double w = 0.0;
    for (const auto& p : solver_->panels(b)) {
      w += bodies::potential_influence(p, x, io).doublet;
      if (solver_->mesh(b).mirror_z0) w += bodies::potential_influence(p, bodies::mirrored(x), io).doublet;
    }
    if (w < -0.5) return true;
  }
  return false;
}

namespace {

// Moller-Trumbore: does the segment a + t (b - a), 0 <= t <= 1, meet triangle (p, q, r)?
bool segment_meets_triangle(const Vec3& a, const Vec3& b, const Vec3& p, const Vec3& q, const Vec3& r) {
  const Vec3 d = b - a, e1 = q - p, e2 = r - p;
  const Vec3 h = d.cross(e2);
  const double det = e1.dot(h);
  const double scale = e1.norm() * e2.norm() * d.norm();
  if (std::abs(det) <= 1e-14 * scale) return false;  // parallel to the triangle's plane
  const Vec3 s = a - p;
  const double u = s.dot(h) / det;
  if (u < 0.0 || u > 1.0) return false;
  const Vec3 qv = s.cross(e1);
  const double w = d.dot(qv) / det;
  if (w < 0.0 || u + w > 1.0) return false;
  const double t = e2.dot(qv) / det;
  return t >= 0.0 && t <= 1.0;
}

}  // namespace

int BodyCoupling::crossed_body(const Vec3& a, const Vec3& b) const {
  // (The bodies lie above the water, as the sails do: a segment and the images cannot meet.)
  for (int k = 0; k < body_count(); ++k) {
    const Box& box = boxes_[size_t(k)];
    if ((a.cwiseMax(b).array() < box.lo.array()).any() || (a.cwiseMin(b).array() > box.hi.array()).any())
      continue;
    const bodies::BodyMesh& m = solver_->mesh(k);
    for (const auto& c : m.panels) {
      const Vec3& p0 = m.vertices_gff_m[size_t(c[0])];
      if (segment_meets_triangle(a, b, p0, m.vertices_gff_m[size_t(c[1])], m.vertices_gff_m[size_t(c[2])]))
        return k;
      if (c[3] >= 0 &&
          segment_meets_triangle(a, b, p0, m.vertices_gff_m[size_t(c[2])], m.vertices_gff_m[size_t(c[3])]))
        return k;
    }
  }
  return -1;
}

int BodyCoupling::keep_outside(std::vector<Wake>& wakes, double standoff_fraction) const {
  int moved = 0;
  for (Wake& w : wakes)
    for (size_t k = 2; k < w.rows.size(); ++k)
      for (Vec3& x : w.rows[k]) {
        throw_if_cancelled("aero wake kept outside the bodies");
        for (int pass = 0; pass < 4 && inside(x); ++pass) {
          const bodies::Panel* best = nullptr;
          double d2 = std::numeric_limits<double>::max();
          for (int b = 0; b < body_count(); ++b)
            for (const auto& p : solver_->panels(b)) {
              const double e = (p.centroid_gff_m - x).squaredNorm();
              if (e < d2) {
                d2 = e;
                best = &p;
              }
            }
          const double depth = best->normal.dot(best->centroid_gff_m - x);
          x += (std::max(depth, 0.0) + standoff_fraction * best->diameter_m) * best->normal;
          if (pass == 0) ++moved;
        }
        if (opt_.mirror) x.z() = std::max(x.z(), 0.0);
      }
  return moved;
}

}  // namespace telltale::aero
