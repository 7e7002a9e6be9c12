// SPDX-License-Identifier: GPL-3.0-or-later
// Treecode for vortex segments with cluster-cluster interactions (aero/detail/treecode.h).
//
// The expansions themselves (their algebra, with the formulas) are in
// aero/treecode_expansion.cpp.
#include "aero/detail/treecode.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <numeric>

#include "aero/detail/treecode_expansion.h"
#include "aero/solver.h"
#include "core/constants.h"
#include "core/run.h"

namespace telltale::aero {
namespace {

constexpr double kInv4Pi = 1.0 / (4.0 * constants::kPi);
using tree::kMaxOrder;
using tree::Tables;
using tree::tables;

/// Distance, in core radii, beyond which a cluster may use its (singular) expansion whatever
/// its strength. The regularised kernel acts on the distance h from the segment's LINE, so it
/// differs from the singular one not only by (delta/h)^4 / 2 (Vatistas 2) or (delta/h)^2
/// (Vatistas 1) off the line, but also for a point nearly in line with a far segment (h <
/// delta at any distance), by up to delta / distance of that segment's velocity: on a wake,
/// whose points sit on its vortex lines, this was the treecode's largest error (1e-3 of the
/// rms speed with clusters accepted from 15 core radii on the 20k-segment sheet of
/// tests/aero/treecode_test.cpp at 64 per leaf; 7e-5 / 5e-5 from 60 / 80 radii, the same at
/// opening angles 0.4 and 0.5 and orders 8 and 9). Nearer, a pair is taken only if the bound
/// of its cores' effect, weighted by the segments' strengths and directions, is within its
/// allowance (Allowance below).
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

/// The line directions of SegmentTree::CoreBins: the cube's axes, face and body diagonals.
const Vec3& core_bin_direction(int c) {
  static const std::array<Vec3, SegmentTree::kCoreBins> d = [] {
    std::array<Vec3, SegmentTree::kCoreBins> v{};
    const double a = 1.0 / std::sqrt(2.0), b = 1.0 / std::sqrt(3.0);
    v = {Vec3(1, 0, 0),  Vec3(0, 1, 0),  Vec3(0, 0, 1), Vec3(a, a, 0),  Vec3(a, -a, 0),
         Vec3(a, 0, a),  Vec3(a, 0, -a), Vec3(0, a, a), Vec3(0, a, -a), Vec3(b, b, b),
         Vec3(b, b, -b), Vec3(b, -b, b), Vec3(-b, b, b)};
    return v;
  }();
  return d[size_t(c)];
}

/// The allowances of one far pair, in units of the velocity scale (docs/theory.md §3):
/// - its cores: the bound of core_sum() at most 0.3 x the tolerance (kTreeErrorTolerance).
///   The bound is the worst case (every segment at its most harmful distance from the targets,
///   all in phase) and is not summed over a target's pairs: on the sheets of
///   tests/aero/treecode_test.cpp the largest point error stays the distance margin's alone
///   (4.5e-5 at 50k, the same with the whole tolerance; 1.2e-4 with every core ignored), but
///   on the default sloop (30 x 10, 200 steps) the sampled error reached 8.7e-5 with the whole
///   tolerance and 2.9e-5 with 0.3 of it (4.6e-5 with the margin alone).
/// - its truncation: U rho^q / (1 - rho) (U the pair's largest speed) at most a tenth of the
///   tolerance, never above the order the opening angle's rule gives: weak pairs take a lower
///   order (a third fewer M2L terms at 50k, the errors unchanged; a whole tolerance gave 3e-4).
constexpr double kCoreAllowance = 0.3 * kTreeErrorTolerance;
constexpr double kTruncationAllowance = 0.1 * kTreeErrorTolerance;

/// A far pair's order (0: not far) and whether only its strength-weighted core bound let it.
struct Far {
  int order = 0;
  bool by_strength = false;
};

/// The acceptance test of a pair of cells (docs/theory.md §3): the opening angle, then the
/// cores (by distance, or by strength and direction) and the order by strength.
class Allowance {
 public:
  Allowance(const TreeSettings& s, CoreModel m, double velocity_scale)
      : theta_(s.opening_angle),
        log_budget_(s.order * std::log(s.opening_angle) * (1.0 - 1e-12)),
        model_(m),
        core_allow_(kCoreAllowance * velocity_scale),
        trunc_allow_(kTruncationAllowance * velocity_scale) {}

  /// The pair of a target cell and the source cell S (bins C), centres c_s + R apart
  /// (d = |R|), radii summing to rr: its order if it may use the expansions, else 0.
  Far far(const Tables& T, const SegmentTree::Node& S, const SegmentTree::CoreBins& C, const Vec3& R,
          double d, double rr) const {
    if (!(rr < theta_ * d)) return {};
    const double D = d - rr;  // the least distance of a target to a source segment
    const double rho = rr / d;
    Far f;
    f.order = T.pair_order(rho, log_budget_);
    const double U = kInv4Pi * S.strength / (D * D);      // the pair's speed, at most
    const double ratio = trunc_allow_ * (1.0 - rho) / U;  // rho^q <= ratio
    if (!(ratio < 1.0))
      f.order = 1;
    else if (rho > 0.0 && ratio > 0.0)  // (no scale, e.g. all samples 0: the opening angle's order)
      f.order = std::clamp(int(std::ceil(std::log(ratio) / std::log(rho))), 1, f.order);
    if (d <= rr + S.core_reach) {  // inside the distance margin: the cores' bound decides
      if (!(kInv4Pi * core_sum(C, R, d, rr) <= core_allow_ * D * D * D)) return {};
      f.by_strength = true;
    }
    return f;
  }

 private:
  /// Over the bins, their strength x the largest h (1 - K(h)) / delta of a member at the
  /// targets: h >= d sin(phi) - rr, phi the least angle of a member's line from R. Times
  /// 1 / (4 pi D^3), the bound of the two kernels' difference over the pair.
  double core_sum(const SegmentTree::CoreBins& C, const Vec3& R, double d, double rr) const {
    double sum = 0.0;
    for (int c = 0; c < SegmentTree::kCoreBins; ++c) {
      if (C.strength[size_t(c)] <= 0.0) continue;
      const double cu = std::min(1.0, std::abs(R.dot(core_bin_direction(c))) / d),
                   cs = C.cos_spread[size_t(c)];
      double x = 0.0;  // h / delta, at least
      if (cu < cs) {   // sin(angle(R, bin) - spread)
        const double sin_phi = std::sqrt(1.0 - cu * cu) * cs - cu * std::sqrt(std::max(0.0, 1.0 - cs * cs));
        x = (d * sin_phi - rr) / C.core_max;
      }
      sum += C.strength[size_t(c)] * core_deviation_bound(model_, x);
    }
    return sum;
  }
  double theta_, log_budget_;
  CoreModel model_;
  double core_allow_, trunc_allow_;
};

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

/// Appends segments [begin, end) of s to o.
void append_range(const SegmentSet& s, int begin, int end, SegmentSet& o) {
  const auto b = std::ptrdiff_t(begin), e = std::ptrdiff_t(end);
  auto put = [&](const std::vector<double>& from, std::vector<double>& to) {
    to.insert(to.end(), from.begin() + b, from.begin() + e);
  };
  put(s.ax, o.ax);
  put(s.ay, o.ay);
  put(s.az, o.az);
  put(s.bx, o.bx);
  put(s.by, o.by);
  put(s.bz, o.bz);
  put(s.gamma, o.gamma);
  put(s.core_term, o.core_term);
}

}  // namespace

double core_deviation_bound(CoreModel model, double x) {
  // h (1 - K(h)) / delta peaks at h = 0.6272 delta (0.3976, Vatistas 2) and at h = delta (0.5,
  // Vatistas 1); beyond, 1 - K <= (delta / h)^4 / 2 and (delta / h)^2 bound its tail.
  switch (model) {
    case CoreModel::kVatistas2:
      return x > 0.6272 ? std::min(0.3976, 0.5 / (x * x * x)) : 0.3976;
    case CoreModel::kVatistas1:
      return x > 1.0 ? std::min(0.5, 1.0 / x) : 0.5;
    case CoreModel::kSingular:
      return 0.0;
  }
  return 0.0;
}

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
  bins_.assign(nodes_.size(), CoreBins{});
  // Per segment once: its |Gamma| l, its core, its direction's bin and cosine from it.
  struct Item {
    double w = 0.0, delta = 0.0, cos = 1.0;
    int bin = -1;
  };
  std::vector<Item> items(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const auto u = size_t(k);
    const Vec3 l = Vec3(s_.bx[u], s_.by[u], s_.bz[u]) - Vec3(s_.ax[u], s_.ay[u], s_.az[u]);
    const double len = l.norm();
    Item& it = items[u];
    it.w = std::abs(s_.gamma[u]) * len;
    it.delta = core_radius_m(s_, k, model_);
    if (len <= 0.0 || it.w * it.delta <= 0.0) continue;
    for (int c = 0; c < kCoreBins; ++c) {
      const double cu = std::abs(l.dot(core_bin_direction(c))) / len;
      if (it.bin < 0 || cu > it.cos) it.cos = cu, it.bin = c;
    }
  }
  std::vector<Vec3> lo_of(nodes_.size()), hi_of(nodes_.size());
  // Post-order (children have larger indices than their parent): each node's bounds, from
  // its segments (a leaf) or its children.
  for (int id = static_cast<int>(nodes_.size()) - 1; id >= 0; --id) {
    Node& N = nodes_[size_t(id)];
    Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);
    double core = 0.0;
    N.strength = 0.0;
    CoreBins& C = bins_[size_t(id)];
    C.cos_spread.fill(1.0);
    if (N.leaf()) {
      for (int k = N.begin; k < N.end; ++k) {
        const auto u = size_t(k);
        lo = lo.cwiseMin(Vec3(s_.ax[u], s_.ay[u], s_.az[u])).cwiseMin(Vec3(s_.bx[u], s_.by[u], s_.bz[u]));
        hi = hi.cwiseMax(Vec3(s_.ax[u], s_.ay[u], s_.az[u])).cwiseMax(Vec3(s_.bx[u], s_.by[u], s_.bz[u]));
        const Item& it = items[u];
        core = std::max(core, it.delta);
        N.strength += it.w;
        if (it.bin < 0) continue;
        C.strength[size_t(it.bin)] += it.w * it.delta;
        C.cos_spread[size_t(it.bin)] = std::min(C.cos_spread[size_t(it.bin)], it.cos);
      }
    } else {
      for (int ci = 0; ci < N.children; ++ci) {
        const auto ch = size_t(N.child[size_t(ci)]);
        lo = lo.cwiseMin(lo_of[ch]);
        hi = hi.cwiseMax(hi_of[ch]);
        core = std::max(core, bins_[ch].core_max);
        N.strength += nodes_[ch].strength;
        for (int c = 0; c < kCoreBins; ++c) {
          C.strength[size_t(c)] += bins_[ch].strength[size_t(c)];
          C.cos_spread[size_t(c)] = std::min(C.cos_spread[size_t(c)], bins_[ch].cos_spread[size_t(c)]);
        }
      }
    }
    lo_of[size_t(id)] = lo;
    hi_of[size_t(id)] = hi;
    C.core_max = core;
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

void SegmentTree::sample(const std::vector<Vec3>& points, Plan& P) const {
  const size_t n = std::min(points.size(), size_t(kTreeErrorSamples));
  P.sample_at.resize(n);
  P.sample_velocity.resize(n);
  double sum = 0.0;
  for (size_t k = 0; k < n; ++k) {
    P.sample_at[k] = k * points.size() / n + points.size() / (2 * n);
    P.sample_velocity[k] = induced_velocity(s_, model_, points[P.sample_at[k]]);
    sum += P.sample_velocity[k].squaredNorm();
  }
  P.velocity_scale = n > 0 ? std::sqrt(sum / double(n)) : 0.0;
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
  tree::gauss(settings_.order / 2 + 1, gt, gw);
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
          tree::add_weighted(nc, gw[g], mono.data(), wsum.data());
        }
        tree::add_moments(nc, s_.gamma[u] * l, wsum.data(), M);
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
  // The allowance of one far pair [m/s]: a fraction of the targets' velocity scale.
  sample(points, P);
  const Allowance allow(settings_, model_, P.velocity_scale);
  // Dual traversal: far pairs (M2L) per target node, near pairs (direct) per target leaf.
  P.far.assign(tn.size(), {});
  P.far_order.assign(tn.size(), {});
  P.near.assign(tn.size(), {});
  std::vector<std::pair<int, int>> stack{{0, 0}};
  while (!stack.empty()) {
    const auto [t, s] = stack.back();
    stack.pop_back();
    const Node &A = tn[size_t(t)], &B = nodes_[size_t(s)];
    const double d = (A.centre - B.centre).norm(), rr = A.radius + B.radius;
    const Far f = allow.far(T, B, bins_[size_t(s)], A.centre - B.centre, d, rr);
    // A pair of leaves is summed directly where that is cheaper than its M2L (and exact).
    if (f.order > 0 && !(A.leaf() && B.leaf() &&
                         double(A.end - A.begin) * double(B.end - B.begin) <=
                             kM2lTermPairs * T.m2l_count[size_t(f.order)])) {
      P.far[size_t(t)].push_back(s);
      P.far_order[size_t(t)].push_back(f.order);
      P.m2l_terms += T.m2l_count[size_t(f.order)];
      P.core_weighted_pairs += f.by_strength ? 1 : 0;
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
  moments();  // built once, before the team reads them
  const int nt = team_size(threads);
  const int nn = static_cast<int>(tn.size());
  std::vector<double> L(tn.size() * size_t(3 * nc), 0.0);
  const CancellationToken* stop = active_cancel_token();  // the team does not share the thread_local
#pragma omp parallel num_threads(nt) if (nt > 1 && points.size() > 64)
  {
    std::vector<double> a(size_t(T.count_p));
#pragma omp for schedule(dynamic, 4)
    for (int t = 0; t < nn; ++t) {
      if (stop != nullptr && stop->cancel_requested()) continue;
      double* Lt = L.data() + size_t(t) * size_t(3 * nc);
      for (size_t f = 0; f < far[size_t(t)].size(); ++f) {
        const int s = far[size_t(t)][f], q_order = plan.far_order[size_t(t)][f];
        const Vec3 R = tn[size_t(t)].centre - nodes_[size_t(s)].centre;
        T.taylor(R, T.count[size_t(q_order)], a.data());
        const double* M = moments_.data() + size_t(s) * size_t(3 * nc);  // (built above)
        tree::m2l_terms(T, q_order, a.data(), M, Lt);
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
    const int nw = T.count[size_t(T.p - 1)];  // the curl's coefficients: degree <= p - 1
    std::vector<double> W(size_t(3 * nw));
    SegmentSet near_set;
#pragma omp for schedule(dynamic, 4)
    for (int t = 0; t < nn; ++t) {
      const Node& N = tn[size_t(t)];
      if (!N.leaf() || (stop != nullptr && stop->cancel_requested())) continue;
      // The near leaves' segments gathered once per target leaf (contiguous, in tree order):
      // one vectorised sum per point instead of a call, a remainder and a reduction per leaf.
      near_set.clear();
      for (int s : near[size_t(t)])
        append_range(s_, nodes_[size_t(s)].begin, nodes_[size_t(s)].end, near_set);
      // The local expansion's curl, once per leaf: v = -(1 / 4 pi) W . x^i (aero/treecode_expansion.h).
      tree::curl_coefficients(T, L.data() + size_t(t) * size_t(3 * nc), W.data());
      for (int k = N.begin; k < N.end; ++k) {
        const auto u = size_t(order[size_t(k)]);
        const Vec3& x = points[u];
        T.monomials(x - N.centre, mono.data(), nw);
        Vec3 v = -kInv4Pi * tree::dot3(nw, mono.data(), W.data());
        if (near_set.size() > 0) v += induced_velocity(near_set, model_, x);
        velocity[u] += v;
      }
    }
  }
  throw_if_cancelled("aero induced velocities (treecode)");
}

}  // namespace telltale::aero
