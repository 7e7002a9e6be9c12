// SPDX-License-Identifier: GPL-3.0-or-later
// The matrix-free lattice system (aero/detail/matrix_free.h, docs/theory.md §3).
#include "aero/detail/matrix_free.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "aero/detail/gmres.h"
#include "aero/detail/induced_velocity.h"
#include "core/run.h"

namespace telltale::aero {
namespace {

/// The segments of `rings` of grid G into U once each (unit strength); map: grid segment ->
/// index in U.
void add_ring_segments(const RingGrid& G, const std::vector<double>& core_m, const std::vector<int>& rings,
                       CoreModel model, std::vector<int>& map, SegmentSet& U) {
  map.assign(size_t(G.segment_count()), -1);
  int seg[4];
  double sign[4];
  Vec3 a, b;
  for (int r : rings) {
    G.ring_segments(r, seg, sign);
    for (int s : seg) {
      if (map[size_t(s)] >= 0) continue;
      map[size_t(s)] = U.size();
      G.segment_ends(s, a, b);
      U.add(a, b, 1.0, core_m[size_t(s)], model);
    }
  }
}

double ring_sum(const RingGrid& G, int r, const std::vector<int>& map, const double* v) {
  int seg[4];
  double sign[4];
  G.ring_segments(r, seg, sign);
  double sum = 0.0;
  for (int c = 0; c < 4; ++c) sum += sign[c] * v[map[size_t(seg[c])]];
  return sum;
}

}  // namespace

MatrixFreeSystem::MatrixFreeSystem(const SystemLayout& layout, const std::vector<SurfaceLattice>& surfaces,
                                   const std::vector<Wake>& wakes, const Options& opt)
    : layout_(&layout), surfaces_(&surfaces), opt_(opt) {
  for (size_t s = 0; s < surfaces.size(); ++s) {
    near_.push_back(wakes[s].ring_grid(0, wakes[s].matrix_rows));
    near_core_.push_back(wakes[s].segment_cores(near_.back(), 0));
  }
  for (const auto& b : layout.blocks) {
    const SurfaceLattice& L = surfaces[size_t(b.component)];
    colloc_.insert(colloc_.end(), L.collocation.begin(), L.collocation.end());
    normal_.insert(normal_.end(), L.normal.begin(), L.normal.end());
    // Blocks of whole strips (strip j: unknowns j panels_i ... + panels_i - 1, with its
    // trailing-edge ring and so its near-wake rings).
    const int strips = matrix_free_block_strips(L.panels_i);
    for (int j = 0; j < L.panels_j; j += strips) {
      Block k;
      k.sail = b.component;
      k.offset = b.offset + j * L.panels_i;
      k.size = std::min(strips, L.panels_j - j) * L.panels_i;
      blocks_.push_back(std::move(k));
    }
  }
  const int nb = block_count();
  const CancellationToken* stop = active_cancel_token();
#pragma omp parallel for schedule(dynamic, 1) num_threads(team_size(opt.threads)) if (nb > 1)
  for (int k = 0; k < nb; ++k) {
    if (stop != nullptr && stop->cancel_requested()) continue;
    blocks_[size_t(k)].lu.compute(block_matrix(blocks_[size_t(k)]));
  }
  throw_if_cancelled("aero matrix-free preconditioner");
}

Eigen::MatrixXd MatrixFreeSystem::block_matrix(const Block& b) const {
  const SurfaceLattice& L = (*surfaces_)[size_t(b.sail)];
  const RingGrid& N = near_[size_t(b.sail)];
  const int first = b.offset - layout_->blocks[size_t(b.sail)].offset;  // first ring of the sail
  const int mr = N.nvi - 1;                                             // near-wake rings per strip
  std::vector<int> rings, near_rings;
  for (int r = first; r < first + b.size; ++r) {
    rings.push_back(r);
    if (r % L.panels_i == L.panels_i - 1)
      for (int k = 0; k < mr; ++k) near_rings.push_back((r / L.panels_i) * mr + k);
  }
  SegmentSet U;
  std::vector<int> map, near_map;
  add_ring_segments(L.rings, L.segment_core_m, rings, opt_.core_model, map, U);
  const int nbound = U.size();
  add_ring_segments(N, near_core_[size_t(b.sail)], near_rings, opt_.core_model, near_map, U);
  for (int& m : near_map)
    if (m >= 0) m -= nbound;
  const int nseg = U.size();
  if (opt_.mirror) U.append_mirror_images(nseg);
  Eigen::MatrixXd A(b.size, b.size);
  std::vector<double> buf(size_t(U.size()));
  for (int row = 0; row < b.size; ++row) {
    const int p = first + row;
    normal_influence_row(U, opt_.core_model, L.collocation[size_t(p)], L.normal[size_t(p)], buf.data());
    if (opt_.mirror)
      for (int k = 0; k < nseg; ++k) buf[size_t(k)] += buf[size_t(k + nseg)];
    for (int c = 0; c < b.size; ++c) {
      const int r = first + c;
      double a = ring_sum(L.rings, r, map, buf.data());
      if (r % L.panels_i == L.panels_i - 1)  // its near-wake rings (implicit Kutta)
        for (int k = 0; k < mr; ++k)
          a += ring_sum(N, (r / L.panels_i) * mr + k, near_map, buf.data() + nbound);
      A(row, c) = a;
    }
  }
  return A;
}

Eigen::VectorXd MatrixFreeSystem::apply(const Eigen::VectorXd& gamma) const {
  SegmentSet S;
  for (const auto& b : layout_->blocks) {
    const SurfaceLattice& L = (*surfaces_)[size_t(b.component)];
    const std::vector<double> g(gamma.data() + b.offset, gamma.data() + b.offset + b.size);
    append_segments(L.rings, L.rings.segment_strengths(g), L.segment_core_m, opt_.core_model, S);
    const RingGrid& N = near_[size_t(b.component)];
    const int mr = N.nvi - 1;
    std::vector<double> near_gamma(size_t(N.ring_count()));
    for (int j = 0; j < L.panels_j; ++j)
      for (int k = 0; k < mr; ++k)
        near_gamma[size_t(j * mr + k)] = g[size_t(j * L.panels_i + L.panels_i - 1)];
    append_segments(N, N.segment_strengths(near_gamma), near_core_[size_t(b.component)], opt_.core_model, S);
  }
  if (opt_.mirror) S.append_mirror_images(S.size());
  std::vector<Vec3> v(colloc_.size(), Vec3::Zero());
  InducedVelocity(S, opt_).add(colloc_, v);
  Eigen::VectorXd y(gamma.size());
  for (Eigen::Index i = 0; i < y.size(); ++i) y(i) = normal_[size_t(i)].dot(v[size_t(i)]);
  return y;
}

Eigen::VectorXd MatrixFreeSystem::precondition(const Eigen::VectorXd& r) const {
  Eigen::VectorXd z(r.size());
  for (const Block& b : blocks_) z.segment(b.offset, b.size) = b.lu.solve(r.segment(b.offset, b.size));
  return z;
}

double MatrixFreeSystem::stored_bytes() const {
  double bytes = 0.0;
  for (const Block& b : blocks_) bytes += 8.0 * b.size * b.size + 4.0 * b.size;  // LU + pivots
  return bytes;
}

// Right-preconditioned restarted GMRES (Saad, Iterative Methods for Sparse Linear Systems,
// alg. 9.5), as aero/linear_solver.cpp's with apply() for the product and the blocks for M^-1.
Eigen::VectorXd MatrixFreeSystem::solve(const Eigen::VectorXd& b, const Eigen::VectorXd& x0,
                                        SolveInfo& info) const {
  info = SolveInfo{};
  const double bn = b.norm();
  if (bn == 0.0) return Eigen::VectorXd::Zero(b.size());
  const double tol = std::max(opt_.gmres_tolerance, kMatrixFreeResidualFloor);
  Eigen::VectorXd x = x0.size() == b.size() ? x0 : precondition(b);
  const int m = std::max(opt_.gmres_max_iterations, 1);
  for (int restart = 0; restart < kRestarts; ++restart) {
    const Eigen::VectorXd r = b - apply(x);
    const double beta = r.norm();
    info.relative_residual = beta / bn;
    if (info.relative_residual <= tol) return x;
    info.iterations += detail::gmres_cycle([&](const Eigen::VectorXd& v) { return apply(precondition(v)); },
                                           [&](const Eigen::VectorXd& v) { return precondition(v); }, r, beta,
                                           bn, tol, m, "aero matrix-free GMRES", x);
  }
  info.relative_residual = (b - apply(x)).norm() / bn;
  return x;
}

}  // namespace telltale::aero
