// SPDX-License-Identifier: GPL-3.0-or-later
// Barnes-Hut treecode for vortex segments (aero/detail/treecode.h).
//
// Far field of a segment set about a centre c, at R = x - c (K(r) = r / |r|^3, the
// segment's velocity (Gamma / 4 pi) int dl x K(x - y), y = c + s):
//   K(R - s) = K - s_j d_j K + (1/2) s_j s_k d_j d_k K + O(|s|^3 / R^5)
// so v_a = (1 / 4 pi) eps_abc [ M0_b K_c - M1_bj d_j K_c + (1/2) M2_bjk d_j d_k K_c ] with
// the moments of the segments taken exactly along each one:
//   M0_b = sum Gamma l_b,  M1_bj = sum Gamma l_b d_j,  M2_bjk = sum Gamma l_b (d_j d_k + l_j l_k / 12),
// d = midpoint - c, l = B - A. Derivatives: d_j K_c = delta_cj / r^3 - 3 R_c R_j / r^5,
// d_j d_k K_c = -3 (delta_cj R_k + delta_ck R_j + delta_jk R_c) / r^5 + 15 R_c R_j R_k / r^7.
#include "aero/detail/treecode.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/constants.h"

namespace telltale::aero {
namespace {

constexpr double kInv4Pi = 1.0 / (4.0 * constants::kPi);

/// The regularised kernel differs from the singular one by (delta/h)^4 / 2 (Vatistas 2) or
/// (delta/h)^2 (Vatistas 1) relative: far enough that this is below 1e-5, a cluster may use
/// its (singular) expansion.
double far_core_factor(CoreModel m) {
  switch (m) {
    case CoreModel::kVatistas2:
      return 15.0;
    case CoreModel::kVatistas1:
      return 300.0;
    case CoreModel::kSingular:
      return 0.0;
  }
  return 0.0;
}

Vec3 midpoint(const SegmentSet& s, int k) {
  const auto u = size_t(k);
  return 0.5 * Vec3(s.ax[u] + s.bx[u], s.ay[u] + s.by[u], s.az[u] + s.bz[u]);
}

Vec3 length_vector(const SegmentSet& s, int k) {
  const auto u = size_t(k);
  return Vec3(s.bx[u] - s.ax[u], s.by[u] - s.ay[u], s.bz[u] - s.az[u]);
}

SegmentSet permuted(const SegmentSet& s, const std::vector<int>& order) {
  SegmentSet o;
  o.reserve(s.size());
  for (int k : order) {
    const auto u = size_t(k);
    o.ax.push_back(s.ax[u]);
    o.ay.push_back(s.ay[u]);
    o.az.push_back(s.az[u]);
    o.bx.push_back(s.bx[u]);
    o.by.push_back(s.by[u]);
    o.bz.push_back(s.bz[u]);
    o.gamma.push_back(s.gamma[u]);
    o.core_term.push_back(s.core_term[u]);
  }
  return o;
}

}  // namespace

SegmentTree::SegmentTree(const SegmentSet& segments, CoreModel model, const TreeSettings& settings)
    : model_(model), settings_(settings) {
  settings_.leaf_size = std::max(settings_.leaf_size, 1);
  // Order the segments along a recursive octant split of their midpoints (built on an index
  // array, then the set is permuted once so that every node is a contiguous range).
  const int n = segments.size();
  std::vector<int> order(static_cast<size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::vector<Vec3> mid(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) mid[size_t(k)] = midpoint(segments, k);
  struct Range {
    int begin, end, depth;
  };
  // Split pass: sort index ranges in place by octant, recursively (explicit stack).
  std::vector<Range> stack{{0, n, 0}};
  while (!stack.empty()) {
    const Range r = stack.back();
    stack.pop_back();
    if (r.end - r.begin <= settings_.leaf_size || r.depth > 40) continue;
    Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);
    for (int k = r.begin; k < r.end; ++k) {
      lo = lo.cwiseMin(mid[size_t(order[size_t(k)])]);
      hi = hi.cwiseMax(mid[size_t(order[size_t(k)])]);
    }
    const Vec3 c = 0.5 * (lo + hi);
    auto octant = [&](int idx) {
      const Vec3& m = mid[size_t(idx)];
      return (m.x() > c.x() ? 1 : 0) | (m.y() > c.y() ? 2 : 0) | (m.z() > c.z() ? 4 : 0);
    };
    std::stable_sort(order.begin() + r.begin, order.begin() + r.end,
                     [&](int a, int b) { return octant(a) < octant(b); });
    int start = r.begin;
    for (int o = 0; o < 8; ++o) {
      int stop = start;
      while (stop < r.end && octant(order[size_t(stop)]) == o) ++stop;
      if (stop > start && stop - start < r.end - r.begin) stack.push_back({start, stop, r.depth + 1});
      start = stop;
    }
  }
  s_ = permuted(segments, order);
  if (n > 0) build(0, n, 0);
}

int SegmentTree::build(int begin, int end, int depth) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  nodes_[size_t(id)].begin = begin;
  nodes_[size_t(id)].end = end;
  if (end - begin > settings_.leaf_size && depth <= 40) {
    // Children: the octant runs the constructor left contiguous (same split rule).
    Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);
    for (int k = begin; k < end; ++k) {
      lo = lo.cwiseMin(midpoint(s_, k));
      hi = hi.cwiseMax(midpoint(s_, k));
    }
    const Vec3 c = 0.5 * (lo + hi);
    auto octant = [&](int k) {
      const Vec3 m = midpoint(s_, k);
      return (m.x() > c.x() ? 1 : 0) | (m.y() > c.y() ? 2 : 0) | (m.z() > c.z() ? 4 : 0);
    };
    int start = begin, slot = 0;
    while (start < end) {
      int stop = start;
      const int o = octant(start);
      while (stop < end && octant(stop) == o) ++stop;
      if (stop - start == end - begin) break;  // all in one octant (coincident midpoints): a leaf
      const int child = build(start, stop, depth + 1);
      nodes_[size_t(id)].child[slot++] = child;
      nodes_[size_t(id)].leaf = false;
      start = stop;
    }
  }
  moments(nodes_[size_t(id)]);
  return id;
}

void SegmentTree::moments(Node& n) const {
  Vec3 c = Vec3::Zero();
  double w = 0.0;
  for (int k = n.begin; k < n.end; ++k) {
    const double l = length_vector(s_, k).norm();
    c += l * midpoint(s_, k);
    w += l;
  }
  n.centre = w > 0.0 ? Vec3(c / w) : midpoint(s_, n.begin);
  n.m1.setZero();
  for (auto& m : n.m2) m.setZero();
  n.m0.setZero();
  double core = 0.0;
  for (int k = n.begin; k < n.end; ++k) {
    const Vec3 l = length_vector(s_, k), d = midpoint(s_, k) - n.centre;
    const double g = s_.gamma[size_t(k)];
    n.radius = std::max(n.radius, d.norm() + 0.5 * l.norm());
    core = std::max(core, core_radius_m(s_, k, model_));
    n.m0 += g * l;
    n.m1 += g * l * d.transpose();
    const Eigen::Matrix3d q = d * d.transpose() + l * l.transpose() / 12.0;
    for (int b = 0; b < 3; ++b) n.m2[b] += g * l(b) * q;
  }
  n.core_reach = far_core_factor(model_) * core;
}

Vec3 SegmentTree::velocity_at(const Vec3& p) const {
  if (nodes_.empty()) return Vec3::Zero();
  Vec3 v = Vec3::Zero(), far = Vec3::Zero();
  int stack[512];
  int top = 0;
  stack[top++] = 0;
  const double theta = settings_.opening_angle;
  while (top > 0) {
    const Node& n = nodes_[size_t(stack[--top])];
    const Vec3 R = p - n.centre;
    const double r2 = R.squaredNorm();
    const double r = std::sqrt(r2);
    if (n.radius < theta * r && r > n.core_reach + n.radius) {
      const double ir2 = 1.0 / r2, ir3 = ir2 / r, ir5 = ir3 * ir2, ir7 = ir5 * ir2;
      const Vec3 K = R * ir3;
      Eigen::Matrix3d G;  // G(b, c): the bracket of the expansion, crossed as eps_abc G_bc
      for (int b = 0; b < 3; ++b) {
        const Vec3 pb = n.m1.row(b).transpose();
        const Vec3 d1 = pb * ir3 - 3.0 * R * (pb.dot(R) * ir5);
        const Eigen::Matrix3d& Q = n.m2[b];
        const Vec3 QR = Q * R;
        const Vec3 d2 = -3.0 * (2.0 * QR + Q.trace() * R) * ir5 + 15.0 * R * (R.dot(QR) * ir7);
        G.row(b) = (n.m0(b) * K - d1 + 0.5 * d2).transpose();
      }
      far += Vec3(G(1, 2) - G(2, 1), G(2, 0) - G(0, 2), G(0, 1) - G(1, 0));
      continue;
    }
    if (n.leaf || top + 8 > 512) {
      v += induced_velocity_range(s_, model_, p, n.begin, n.end);
      continue;
    }
    for (int c : n.child)
      if (c >= 0) stack[top++] = c;
  }
  return v + kInv4Pi * far;
}

void SegmentTree::add_velocity(const std::vector<Vec3>& points, std::vector<Vec3>& velocity,
                               int threads) const {
  const int np = static_cast<int>(points.size());
  const int nt = team_size(threads);
#pragma omp parallel for schedule(dynamic, 16) num_threads(nt) if (nt > 1 && np > 32)
  for (int i = 0; i < np; ++i) velocity[size_t(i)] += velocity_at(points[size_t(i)]);
}

}  // namespace telltale::aero
