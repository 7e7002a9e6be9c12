// SPDX-License-Identifier: GPL-3.0-or-later
// Treecode for vortex segments with cluster-cluster interactions (aero/detail/treecode.h).
//
// Segment velocity as the curl of three Laplace potentials: with phi(x, y) = 1 / |x - y|,
//   v_a(x) = -(1 / 4 pi) eps_abc d_c Psi_b(x),  Psi_b(x) = sum Gamma int dl_b phi(x, y).
// About a source centre c (y = c + s), phi(x, c + s) = sum_k a_k(x, c) s^k with the Taylor
// coefficients a_k = D_y^k phi / k! (multi-indices k, |k| <= p), which obey (Lindsay &
// Krasny, J. Comput. Phys. 172, 2001), with R = x - c:
//   |k| |R|^2 a_k = (2|k| - 1) sum_i R_i a_{k - e_i} - (|k| - 1) sum_i a_{k - 2 e_i}.
// Source moments m_bk = sum Gamma l_b int s^k dt along each segment (Gauss-Legendre, exact
// to degree p), so Psi_b = sum_k a_k m_bk. Far clusters (source S, target T, centres c_s,
// c_t): the local expansion Psi_b(c_t + t) = sum_j L_bj t^j with
//   L_bj = sum_{|j| + |k| <= p} (-1)^|j| C(k + j, j) a_{k + j}(c_t - c_s) m_bk      (M2L),
// shifted down the target tree (L2L, binomial), and at a point
//   d_c Psi_b = sum_j j_c t^(j - e_c) L_bj                                           (L2P).
// One point alone (velocity_at): v_a = (1 / 4 pi) eps_abc sum_k (k_c + 1) a_{k + e_c} m_bk.
#include "aero/detail/treecode.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <numeric>

#include "core/constants.h"
#include "core/legendre.h"
#include "core/run.h"

namespace telltale::aero {
namespace {

constexpr double kInv4Pi = 1.0 / (4.0 * constants::kPi);
constexpr int kMaxOrder = 16;

/// Distance, in core radii, beyond which a cluster may use its (singular) expansion. The
/// regularised kernel acts on the distance h from the segment's LINE, so it differs from the
/// singular one not only by (delta/h)^4 / 2 (Vatistas 2) or (delta/h)^2 (Vatistas 1) off the
/// line, but also for a point nearly in line with a far segment (h < delta at any distance),
/// by up to delta / distance of that segment's velocity: on a wake, whose points sit on its
/// vortex lines, this was the treecode's largest error (1e-3 of the rms speed with clusters
/// accepted from 15 core radii on the 20k-segment sheet of tests/aero/treecode_test.cpp at
/// 64 per leaf; 7e-5 / 5e-5 from 60 / 80 radii, the same at opening angles 0.4 and 0.5 and
/// orders 8 and 9).
double far_core_factor(CoreModel m) {
  switch (m) {
    case CoreModel::kVatistas2:
      return 80.0;
    case CoreModel::kVatistas1:
      return 300.0;
    case CoreModel::kSingular:
      return 0.0;
  }
  return 0.0;
}

/// Multi-indices of total degree <= P (ordered by degree) and the index tables the
/// expansions need; p = the expansion order, P = p + 1 (velocity_at needs a_{k + e_c}).
struct Tables {
  int p = 0, P = 0;
  int count_p = 0, count_P = 0;  ///< multi-indices of degree <= p, <= P
  std::vector<std::array<int, 3>> e;
  std::vector<std::array<int, 3>> minus1, minus2, plus1;  ///< index of k -/+ e_c (-1: none)
  std::vector<double> c1, c2;                             ///< recurrence constants
  struct Pair {
    int j, k, n;
    double c;
  };
  /// M2L terms, j-major: for each j, k = 0, 1, ... (by degree) with |j| + |k| <= p, so a
  /// lower order q takes, for each j of degree <= q, the first count[q - |j|] of them.
  std::vector<int> m2l_n;      ///< index of j + k
  std::vector<double> m2l_c;   ///< (-1)^|j| C(k + j, j)
  std::vector<int> m2l_off;    ///< first term of j
  std::vector<int> deg;        ///< |k|
  std::vector<int> count;      ///< count[q]: the multi-indices of degree <= q
  std::vector<int> m2l_count;  ///< m2l_count[q]: the M2L terms of a pair at order q
  std::vector<Pair> shift;     ///< (j, k, k - j, C(k, j)), j <= k, |k| <= p (M2M, L2L)
  std::vector<int> lut;

  int id(int i, int j, int k) const {
    if (i < 0 || j < 0 || k < 0 || i + j + k > P) return -1;
    return lut[size_t((i * (P + 1) + j) * (P + 1) + k)];
  }

  explicit Tables(int order) : p(order), P(order + 1) {
    lut.assign(size_t((P + 1) * (P + 1) * (P + 1)), -1);
    for (int n = 0; n <= P; ++n)
      for (int i = n; i >= 0; --i)
        for (int j = n - i; j >= 0; --j) {
          lut[size_t((i * (P + 1) + j) * (P + 1) + (n - i - j))] = static_cast<int>(e.size());
          e.push_back({i, j, n - i - j});
          if (n <= p) count_p = static_cast<int>(e.size());
        }
    count_P = static_cast<int>(e.size());
    for (const auto& k : e) {
      std::array<int, 3> m1{}, m2{}, p1{};
      for (int c = 0; c < 3; ++c) {
        auto a = k, b = k, d = k;
        a[size_t(c)] -= 1;
        b[size_t(c)] -= 2;
        d[size_t(c)] += 1;
        m1[size_t(c)] = id(a[0], a[1], a[2]);
        m2[size_t(c)] = id(b[0], b[1], b[2]);
        p1[size_t(c)] = id(d[0], d[1], d[2]);
      }
      minus1.push_back(m1);
      minus2.push_back(m2);
      plus1.push_back(p1);
      const int n = k[0] + k[1] + k[2];
      c1.push_back(n > 0 ? (2.0 * n - 1.0) / n : 0.0);
      c2.push_back(n > 0 ? (n - 1.0) / n : 0.0);
    }
    for (const auto& k : e) deg.push_back(k[0] + k[1] + k[2]);
    auto binom = [](int n, int r) {
      double b = 1.0;
      for (int q = 1; q <= r; ++q) b = b * (n - r + q) / q;
      return b;
    };
    for (int j = 0; j < count_p; ++j)
      for (int k = 0; k < count_p; ++k) {
        const auto &J = e[size_t(j)], &K = e[size_t(k)];
        const int nj = J[0] + J[1] + J[2], nk = K[0] + K[1] + K[2];
        if (nj + nk <= p) {
          const double c = binom(J[0] + K[0], J[0]) * binom(J[1] + K[1], J[1]) * binom(J[2] + K[2], J[2]);
          if (k == 0) m2l_off.push_back(static_cast<int>(m2l_n.size()));
          m2l_n.push_back(id(J[0] + K[0], J[1] + K[1], J[2] + K[2]));
          m2l_c.push_back(nj % 2 == 0 ? c : -c);
        }
        if (J[0] <= K[0] && J[1] <= K[1] && J[2] <= K[2])
          shift.push_back({j, k, id(K[0] - J[0], K[1] - J[1], K[2] - J[2]),
                           binom(K[0], J[0]) * binom(K[1], J[1]) * binom(K[2], J[2])});
      }
    count.assign(size_t(P + 1), 0);
    for (const auto& k : e) ++count[size_t(k[0] + k[1] + k[2])];
    for (int q = 1; q <= P; ++q) count[size_t(q)] += count[size_t(q - 1)];
    m2l_count.assign(size_t(p + 1), 0);
    for (int q = 0; q <= p; ++q)
      for (int j = 0; j < count[size_t(q)]; ++j) m2l_count[size_t(q)] += count[size_t(q - deg[size_t(j)])];
  }

  /// The order a far pair of size ratio rho = (r_t + r_s) / distance needs for the error of
  /// the worst accepted pair (ratio theta at order p): rho^q <= theta^p.
  int pair_order(double rho, double log_budget) const {
    return rho > 0.0 ? std::clamp(int(std::ceil(log_budget / std::log(rho))), 1, p) : 1;
  }

  /// a_k(R) for every multi-index of degree <= degree (count entries).
  void taylor(const Vec3& R, int count, double* a) const {
    const double ir2 = 1.0 / R.squaredNorm();
    a[0] = std::sqrt(ir2);
    for (int q = 1; q < count; ++q) {
      const auto& m1 = minus1[size_t(q)];
      const auto& m2 = minus2[size_t(q)];
      double s1 = 0.0, s2 = 0.0;
      for (int c = 0; c < 3; ++c) {
        if (m1[size_t(c)] >= 0) s1 += R(c) * a[m1[size_t(c)]];
        if (m2[size_t(c)] >= 0) s2 += a[m2[size_t(c)]];
      }
      a[q] = (c1[size_t(q)] * s1 - c2[size_t(q)] * s2) * ir2;
    }
  }

  /// x^k for every multi-index of degree <= p.
  /// m[k] = x^k for |k| <= p: products of the coordinates' powers, independent of each
  /// other (a recurrence over the earlier monomials waited on its own stores).
  void monomials(const Vec3& x, double* m) const {
    std::array<double, kMaxOrder + 1> px, py, pz;
    px[0] = py[0] = pz[0] = 1.0;
    for (int n = 1; n <= p; ++n) {
      px[size_t(n)] = px[size_t(n - 1)] * x(0);
      py[size_t(n)] = py[size_t(n - 1)] * x(1);
      pz[size_t(n)] = pz[size_t(n - 1)] * x(2);
    }
    for (int q = 0; q < count_p; ++q) {
      const auto& k = e[size_t(q)];
      m[q] = px[size_t(k[0])] * py[size_t(k[1])] * pz[size_t(k[2])];
    }
  }
};

const Tables& tables(int order) {
  static std::array<std::once_flag, kMaxOrder + 1> once;
  static std::array<std::unique_ptr<Tables>, kMaxOrder + 1> t;
  std::call_once(once[size_t(order)], [&] { t[size_t(order)] = std::make_unique<Tables>(order); });
  return *t[size_t(order)];
}

/// Recursive octant split of `key` (box centre of each range), leaves of at most `leaf`
/// items; nodes in pre-order (a parent before its children), `order` the item permutation.
void build_octree(const std::vector<Vec3>& key, int leaf, std::vector<int>& order,
                  std::vector<SegmentTree::Node>& nodes) {
  const int n = static_cast<int>(key.size());
  order.resize(size_t(n));
  std::iota(order.begin(), order.end(), 0);
  nodes.clear();
  std::vector<int> scratch(static_cast<size_t>(n));
  auto build = [&](auto& self, int begin, int end, int depth) -> int {
    const int id = static_cast<int>(nodes.size());
    nodes.emplace_back();
    nodes.back().begin = begin;
    nodes.back().end = end;
    if (end - begin <= leaf || depth > 40) return id;
    Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);
    for (int k = begin; k < end; ++k) {
      lo = lo.cwiseMin(key[size_t(order[size_t(k)])]);
      hi = hi.cwiseMax(key[size_t(order[size_t(k)])]);
    }
    if ((hi - lo).maxCoeff() <= 0.0) return id;  // coincident keys: a leaf
    // Split only the dimensions at least half as long as the longest, so that the cells of
    // a long, narrow wake stay nearly cubic (their radius, and so the near field, small).
    const Vec3 c = 0.5 * (lo + hi), ext = hi - lo;
    const double half = 0.5 * ext.maxCoeff();
    const Vec3 cut(ext.x() >= half ? c.x() : HUGE_VAL, ext.y() >= half ? c.y() : HUGE_VAL,
                   ext.z() >= half ? c.z() : HUGE_VAL);
    auto octant = [&](int item) {
      const Vec3& m = key[size_t(item)];
      return (m.x() > cut.x() ? 1 : 0) | (m.y() > cut.y() ? 2 : 0) | (m.z() > cut.z() ? 4 : 0);
    };
    std::array<int, 9> start{};
    for (int k = begin; k < end; ++k) ++start[size_t(octant(order[size_t(k)]) + 1)];
    for (int o = 0; o < 8; ++o) start[size_t(o + 1)] += start[size_t(o)];
    std::array<int, 8> fill{};
    for (int k = begin; k < end; ++k) {
      const int o = octant(order[size_t(k)]);
      scratch[size_t(begin + start[size_t(o)] + fill[size_t(o)]++)] = order[size_t(k)];
    }
    std::copy(scratch.begin() + begin, scratch.begin() + end, order.begin() + begin);
    for (int o = 0; o < 8; ++o) {
      const int b = begin + start[size_t(o)], e = begin + start[size_t(o + 1)];
      if (e == b) continue;
      const int child = self(self, b, e, depth + 1);
      auto& parent = nodes[size_t(id)];
      parent.child[size_t(parent.children++)] = child;
    }
    return id;
  };
  if (n > 0) build(build, 0, n, 0);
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

/// Gauss-Legendre nodes on [-1/2, 1/2] and weights summing to 1, exact to degree 2 n - 1.
void gauss(int n, std::vector<double>& t, std::vector<double>& w) {
  t.assign(size_t(n), 0.0);
  w.assign(size_t(n), 0.0);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(constants::kPi * (i + 0.75) / (n + 0.5));
    // P_n' = n (x P_n - P_{n-1}) / (x^2 - 1)
    const auto slope = [n](double x_, const LegendrePair& q) {
      return n * (x_ * q.p - q.p_prev) / (x_ * x_ - 1.0);
    };
    for (int it = 0; it < 100; ++it) {  // Newton on P_n
      const LegendrePair q = legendre_pair(n, x);
      const double dx = q.p / slope(x, q);
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const double dp = slope(x, legendre_pair(n, x));
    t[size_t(i)] = 0.5 * x;
    w[size_t(i)] = 1.0 / ((1.0 - x * x) * dp * dp);  // 2 / ((1 - x^2) P'^2), halved
  }
}

// Runtime ISA dispatch as for the direct kernel (aero/biot_savart.cpp): FMA and gathers
// where the CPU has them; not under ThreadSanitizer (the ifunc resolver runs before it).
#if defined(__SANITIZE_THREAD__)
#define TELLTALE_TREE_CLONES
#else
#define TELLTALE_TREE_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#endif

/// L_bj += sum_k c_jk a_{j + k} M_bk for |j| + |k| <= q (one far pair, M2L).
TELLTALE_TREE_CLONES void m2l_terms(const Tables& T, int q, const double* a, const double* M, double* L) {
  const int nc = T.count_p;
  const int nj = T.count[size_t(q)];
  for (int j = 0; j < nj; ++j) {
    const int nk = T.count[size_t(q - T.deg[size_t(j)])];
    const int* n = T.m2l_n.data() + T.m2l_off[size_t(j)];
    const double* c = T.m2l_c.data() + T.m2l_off[size_t(j)];
    const double *M0 = M, *M1 = M + nc, *M2 = M + 2 * nc;
    double s0 = 0.0, s1 = 0.0, s2 = 0.0;
#pragma omp simd reduction(+ : s0, s1, s2)
    for (int k = 0; k < nk; ++k) {
      const double f = c[k] * a[n[k]];
      s0 += f * M0[k];
      s1 += f * M1[k];
      s2 += f * M2[k];
    }
    L[j] += s0;
    L[nc + j] += s1;
    L[2 * nc + j] += s2;
  }
}

/// w[c] += weight * mono[c] (one Gauss point of a segment's moments).
TELLTALE_TREE_CLONES void add_weighted(int nc, double weight, const double* __restrict mono,
                                       double* __restrict w) {
#pragma omp simd
  for (int c = 0; c < nc; ++c) w[c] += weight * mono[c];
}

/// M_bc += q_b w_c (a segment's moments from its weighted monomial sums).
TELLTALE_TREE_CLONES void add_moments(int nc, const Vec3& q, const double* __restrict w,
                                      double* __restrict M) {
  const double q0 = q(0), q1 = q(1), q2 = q(2);
  double* __restrict M0 = M, * __restrict M1 = M + nc, * __restrict M2 = M + 2 * nc;
#pragma omp simd
  for (int c = 0; c < nc; ++c) {
    M0[c] += q0 * w[c];
    M1[c] += q1 * w[c];
    M2[c] += q2 * w[c];
  }
}

}  // namespace

SegmentTree::SegmentTree(const SegmentSet& segments, CoreModel model, const TreeSettings& settings)
    : model_(model), settings_(settings) {
  settings_.leaf_size = std::max(settings_.leaf_size, 1);
  settings_.order = std::clamp(settings_.order, 1, kMaxOrder - 1);
  const int n = segments.size();
  std::vector<Vec3> mid(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const auto u = size_t(k);
    mid[u] = 0.5 * Vec3(segments.ax[u] + segments.bx[u], segments.ay[u] + segments.by[u],
                        segments.az[u] + segments.bz[u]);
  }
  std::vector<int> order;
  build_octree(mid, settings_.leaf_size, order, nodes_);
  s_ = permuted(segments, order);
  const double far = far_core_factor(model_);
  // Post-order (children have larger indices than their parent): each node's bounds.
  for (int id = static_cast<int>(nodes_.size()) - 1; id >= 0; --id) {
    Node& N = nodes_[size_t(id)];
    Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);
    double core = 0.0;
    for (int k = N.begin; k < N.end; ++k) {
      const auto u = size_t(k);
      const Vec3 a(s_.ax[u], s_.ay[u], s_.az[u]), b(s_.bx[u], s_.by[u], s_.bz[u]);
      lo = lo.cwiseMin(a).cwiseMin(b);
      hi = hi.cwiseMax(a).cwiseMax(b);
      core = std::max(core, core_radius_m(s_, k, model_));
    }
    N.centre = 0.5 * (lo + hi);
    N.core_reach = far * core;
    double r2 = 0.0;
    for (int k = N.begin; k < N.end; ++k) {
      const auto u = size_t(k);
      r2 = std::max({r2, (Vec3(s_.ax[u], s_.ay[u], s_.az[u]) - N.centre).squaredNorm(),
                     (Vec3(s_.bx[u], s_.by[u], s_.bz[u]) - N.centre).squaredNorm()});
    }
    N.radius = std::sqrt(r2);
  }
}

const std::vector<double>& SegmentTree::moments() const {
  std::call_once(moments_once_, [this] { build_moments(); });
  return moments_;
}

void SegmentTree::build_moments() const {
  const Tables& T = tables(settings_.order);
  const int nc = T.count_p;
  moments_.assign(nodes_.size() * size_t(3 * nc), 0.0);
  std::vector<double> gt, gw;
  gauss(settings_.order / 2 + 1, gt, gw);
  std::vector<double> mono(static_cast<size_t>(nc)), wsum(static_cast<size_t>(nc));
  // Post-order: leaves from their segments, parents shifted from their children.
  for (int id = static_cast<int>(nodes_.size()) - 1; id >= 0; --id) {
    const Node& N = nodes_[size_t(id)];
    double* M = moments_.data() + size_t(id) * size_t(3 * nc);
    if (N.leaf()) {
      for (int k = N.begin; k < N.end; ++k) {
        const auto u = size_t(k);
        const Vec3 a(s_.ax[u], s_.ay[u], s_.az[u]), b(s_.bx[u], s_.by[u], s_.bz[u]);
        const Vec3 l = b - a, m = 0.5 * (a + b) - N.centre;
        // m_bk = gamma l_b sum_g w_g s_g^k: the Gauss sum first, then the three components.
        std::fill(wsum.begin(), wsum.end(), 0.0);
        for (size_t g = 0; g < gt.size(); ++g) {
          T.monomials(m + gt[g] * l, mono.data());
          add_weighted(nc, gw[g], mono.data(), wsum.data());
        }
        add_moments(nc, s_.gamma[u] * l, wsum.data(), M);
      }
    } else {
      for (int ci = 0; ci < N.children; ++ci) {
        const int ch = N.child[size_t(ci)];
        const double* Mc = moments_.data() + size_t(ch) * size_t(3 * nc);
        T.monomials(nodes_[size_t(ch)].centre - N.centre, mono.data());
        for (const auto& s : T.shift) {
          const double f = s.c * mono[size_t(s.n)];
          for (int b3 = 0; b3 < 3; ++b3) M[b3 * nc + s.k] += f * Mc[b3 * nc + s.j];
        }
      }
    }
  }
}

Vec3 SegmentTree::velocity_at(const Vec3& p) const {
  if (nodes_.empty()) return Vec3::Zero();
  const Tables& T = tables(settings_.order);
  const int nc = T.count_p;
  std::vector<double> a(size_t(T.count_P));
  Vec3 v = Vec3::Zero();
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();  // H(b, c) = sum_k (k_c + 1) a_{k + e_c} m_bk
  std::vector<int> stack{0};
  const double theta = settings_.opening_angle;
  while (!stack.empty()) {
    const int id = stack.back();
    stack.pop_back();
    const Node& n = nodes_[size_t(id)];
    const Vec3 R = p - n.centre;
    const double r = R.norm();
    if (n.radius < theta * r && r > n.core_reach + n.radius) {
      T.taylor(R, T.count_P, a.data());
      const double* M = moments().data() + size_t(id) * size_t(3 * nc);
      for (int k = 0; k < nc; ++k)
        for (int c = 0; c < 3; ++c) {
          const double w = (T.e[size_t(k)][size_t(c)] + 1) * a[size_t(T.plus1[size_t(k)][size_t(c)])];
          for (int b = 0; b < 3; ++b) H(b, c) += w * M[b * nc + k];
        }
      continue;
    }
    if (n.leaf()) {
      v += induced_velocity_range(s_, model_, p, n.begin, n.end);
      continue;
    }
    for (int ci = 0; ci < n.children; ++ci) stack.push_back(n.child[size_t(ci)]);
  }
  return v + kInv4Pi * Vec3(H(1, 2) - H(2, 1), H(2, 0) - H(0, 2), H(0, 1) - H(1, 0));
}

int SegmentTree::coefficient_count() const {
  return tables(settings_.order).count_p;
}

void SegmentTree::add_velocity(const std::vector<Vec3>& points, std::vector<Vec3>& velocity,
                               int threads) const {
  if (nodes_.empty() || points.empty()) return;
  add_velocity(plan(points), points, velocity, threads);
}

SegmentTree::Plan SegmentTree::plan(const std::vector<Vec3>& points) const {
  Plan P;
  P.points = static_cast<int>(points.size());
  if (nodes_.empty() || points.empty()) return P;
  const Tables& T = tables(settings_.order);
  std::vector<int>& order = P.order;
  std::vector<Node>& tn = P.nodes;
  build_octree(points, settings_.leaf_size, order, tn);
  for (int id = static_cast<int>(tn.size()) - 1; id >= 0; --id) {
    Node& N = tn[size_t(id)];
    Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);
    for (int k = N.begin; k < N.end; ++k) {
      lo = lo.cwiseMin(points[size_t(order[size_t(k)])]);
      hi = hi.cwiseMax(points[size_t(order[size_t(k)])]);
    }
    N.centre = 0.5 * (lo + hi);
    double r2 = 0.0;
    for (int k = N.begin; k < N.end; ++k)
      r2 = std::max(r2, (points[size_t(order[size_t(k)])] - N.centre).squaredNorm());
    N.radius = std::sqrt(r2);
  }
  // Dual traversal: far pairs (M2L) per target node, near pairs (direct) per target leaf.
  P.far.assign(tn.size(), {});
  P.near.assign(tn.size(), {});
  const double theta = settings_.opening_angle;
  const double log_budget = T.p * std::log(theta) * (1.0 - 1e-12);
  std::vector<std::pair<int, int>> stack{{0, 0}};
  while (!stack.empty()) {
    const auto [t, s] = stack.back();
    stack.pop_back();
    const Node &A = tn[size_t(t)], &B = nodes_[size_t(s)];
    const double d = (A.centre - B.centre).norm(), rr = A.radius + B.radius;
    if (rr < theta * d && d > rr + B.core_reach) {
      P.far[size_t(t)].push_back(s);
      P.m2l_terms += T.m2l_count[size_t(T.pair_order(rr / d, log_budget))];
    } else if (A.leaf() && B.leaf()) {
      P.near[size_t(t)].push_back(s);
      P.near_pairs += double(A.end - A.begin) * double(B.end - B.begin);
    } else if (B.leaf() || (!A.leaf() && A.radius >= B.radius)) {
      for (int ci = 0; ci < A.children; ++ci) stack.emplace_back(A.child[size_t(ci)], s);
    } else {
      for (int ci = 0; ci < B.children; ++ci) stack.emplace_back(t, B.child[size_t(ci)]);
    }
  }
  return P;
}

void SegmentTree::add_velocity(const Plan& plan, const std::vector<Vec3>& points, std::vector<Vec3>& velocity,
                               int threads) const {
  if (nodes_.empty() || points.empty()) return;
  const Tables& T = tables(settings_.order);
  const int nc = T.count_p;
  const std::vector<int>& order = plan.order;
  const std::vector<Node>& tn = plan.nodes;
  const auto& far = plan.far;
  const auto& near = plan.near;
  const double theta = settings_.opening_angle;
  moments();  // built once, before the team reads them
  const int nt = team_size(threads);
  const int nn = static_cast<int>(tn.size());
  std::vector<double> L(tn.size() * size_t(3 * nc), 0.0);
  const double log_budget = T.p * std::log(theta) * (1.0 - 1e-12);
  const CancellationToken* stop = active_cancel_token();  // the team does not share the thread_local
#pragma omp parallel num_threads(nt) if (nt > 1 && points.size() > 64)
  {
    std::vector<double> a(size_t(T.count_p));
#pragma omp for schedule(dynamic, 4)
    for (int t = 0; t < nn; ++t) {
      if (stop != nullptr && stop->cancel_requested()) continue;
      double* Lt = L.data() + size_t(t) * size_t(3 * nc);
      for (int s : far[size_t(t)]) {
        const Vec3 R = tn[size_t(t)].centre - nodes_[size_t(s)].centre;
        const int q_order =
            T.pair_order((tn[size_t(t)].radius + nodes_[size_t(s)].radius) / R.norm(), log_budget);
        T.taylor(R, T.count[size_t(q_order)], a.data());
        const double* M = moments_.data() + size_t(s) * size_t(3 * nc);  // (built above)
        m2l_terms(T, q_order, a.data(), M, Lt);
      }
    }
  }
  throw_if_cancelled("aero induced velocities (treecode)");
  // Down the target tree (pre-order: a parent's expansion is complete before its children).
  {
    std::vector<double> mono(static_cast<size_t>(nc));
    for (int t = 0; t < nn; ++t) {
      const Node& N = tn[size_t(t)];
      const double* Lp = L.data() + size_t(t) * size_t(3 * nc);
      for (int ci = 0; ci < N.children; ++ci) {
        const int ch = N.child[size_t(ci)];
        double* Lc = L.data() + size_t(ch) * size_t(3 * nc);
        T.monomials(tn[size_t(ch)].centre - N.centre, mono.data());
        for (const auto& s : T.shift) {
          const double f = s.c * mono[size_t(s.n)];
          for (int b = 0; b < 3; ++b) Lc[b * nc + s.j] += f * Lp[b * nc + s.k];
        }
      }
    }
  }
  // Leaves: the local expansion at each point, and the near field summed directly.
#pragma omp parallel num_threads(nt) if (nt > 1 && points.size() > 64)
  {
    std::vector<double> mono(static_cast<size_t>(nc));
    std::vector<std::pair<int, int>> ranges;
#pragma omp for schedule(dynamic, 4)
    for (int t = 0; t < nn; ++t) {
      const Node& N = tn[size_t(t)];
      if (!N.leaf() || (stop != nullptr && stop->cancel_requested())) continue;
      ranges.clear();  // contiguous source ranges of the near leaves, merged
      for (int s : near[size_t(t)]) ranges.emplace_back(nodes_[size_t(s)].begin, nodes_[size_t(s)].end);
      std::sort(ranges.begin(), ranges.end());
      size_t m = 0;
      for (size_t k = 1; k < ranges.size(); ++k) {
        if (ranges[k].first == ranges[m].second)
          ranges[m].second = ranges[k].second;
        else
          ranges[++m] = ranges[k];
      }
      if (!ranges.empty()) ranges.resize(m + 1);
      const double* Lt = L.data() + size_t(t) * size_t(3 * nc);
      for (int k = N.begin; k < N.end; ++k) {
        const auto u = size_t(order[size_t(k)]);
        const Vec3& x = points[u];
        T.monomials(x - N.centre, mono.data());
        Eigen::Matrix3d G = Eigen::Matrix3d::Zero();  // G(b, c) = d_c Psi_b
        for (int j = 1; j < nc; ++j) {
          const auto& m1 = T.minus1[size_t(j)];
          const auto& ej = T.e[size_t(j)];
          for (int c = 0; c < 3; ++c) {
            if (m1[size_t(c)] < 0) continue;
            const double w = ej[size_t(c)] * mono[size_t(m1[size_t(c)])];
            for (int b = 0; b < 3; ++b) G(b, c) += w * Lt[b * nc + j];
          }
        }
        Vec3 v = -kInv4Pi * Vec3(G(1, 2) - G(2, 1), G(2, 0) - G(0, 2), G(0, 1) - G(1, 0));
        for (const auto& r : ranges) v += induced_velocity_range(s_, model_, x, r.first, r.second);
        velocity[u] += v;
      }
    }
  }
  throw_if_cancelled("aero induced velocities (treecode)");
}

}  // namespace telltale::aero
