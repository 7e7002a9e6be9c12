// SPDX-License-Identifier: GPL-3.0-or-later
#include "coupling/detail/transfer.h"

#include <nanoflann.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace telltale::coupling {
namespace {

struct PointCloud {
  const std::vector<Vec3>* pts;
  size_t kdtree_get_point_count() const { return pts->size(); }
  double kdtree_get_pt(size_t idx, size_t dim) const { return (*pts)[idx][static_cast<int>(dim)]; }
  template <class BBox>
  bool kdtree_get_bbox(BBox&) const {
    return false;
  }
};

using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointCloud>,
                                                   PointCloud, 3, uint32_t>;

}  // namespace

PanelToNodeTransfer::PanelToNodeTransfer(const std::vector<Vec3>& centres, const std::vector<Vec3>& normals,
                                         const std::vector<Vec3>& nodes, int neighbours) {
  if (centres.empty() || centres.size() != normals.size())
    throw std::invalid_argument(
        "PanelToNodeTransfer: panel centres and normals must be non-empty and equal in size");
  PointCloud cloud{&centres};
  KdTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  const size_t k = std::min<size_t>(static_cast<size_t>(std::max(1, neighbours)), centres.size());
  std::vector<uint32_t> idx(k);
  std::vector<double> d2(k);
  weights_.resize(nodes.size());
  proj_dist_.resize(nodes.size());
  for (size_t n = 0; n < nodes.size(); ++n) {
    // Normal projection on the plane of the nearest panel (paper: "each structures vertex
    // point is projected normally onto the aero grid").
    uint32_t nearest = 0;
    double nd2 = 0;
    tree.knnSearch(nodes[n].data(), 1, &nearest, &nd2);
    const Vec3& c = centres[nearest];
    const Vec3& nrm = normals[nearest];
    const double h = (nodes[n] - c).dot(nrm);
    const Vec3 q = nodes[n] - h * nrm;
    proj_dist_[n] = std::abs(h);
    // Inverse squared distance over the aero points around the projected location.
    const size_t found = tree.knnSearch(q.data(), k, idx.data(), d2.data());
    Weights& W = weights_[n];
    const double tiny = 1e-12 * (1.0 + d2[found - 1]);
    if (d2[0] <= tiny) {
      W.panel = {static_cast<int>(idx[0])};
      W.w = {1.0};
      continue;
    }
    double sum = 0;
    for (size_t m = 0; m < found; ++m) {
      W.panel.push_back(static_cast<int>(idx[m]));
      W.w.push_back(1.0 / d2[m]);
      sum += 1.0 / d2[m];
    }
    for (double& w : W.w) w /= sum;
  }
  index_columns(centres, nodes);
}

// The column sums of the weights (distribute()) and, for a panel no node's mean uses, the
// nearest node (a structures grid coarser than the aero grid skips panels).
void PanelToNodeTransfer::index_columns(const std::vector<Vec3>& centres, const std::vector<Vec3>& nodes) {
  column_sum_.assign(centres.size(), 0.0);
  nearest_node_.assign(centres.size(), -1);
  for (const Weights& W : weights_)
    for (size_t m = 0; m < W.panel.size(); ++m) column_sum_[static_cast<size_t>(W.panel[m])] += W.w[m];
  if (nodes.empty() || std::all_of(column_sum_.begin(), column_sum_.end(), [](double c) { return c > 0.0; }))
    return;
  PointCloud cloud{&nodes};
  KdTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  for (size_t p = 0; p < centres.size(); ++p) {
    if (column_sum_[p] > 0.0) continue;
    uint32_t nearest = 0;
    double d2 = 0;
    tree.knnSearch(centres[p].data(), 1, &nearest, &d2);
    nearest_node_[p] = static_cast<int>(nearest);
  }
}

PanelToNodeTransfer::~PanelToNodeTransfer() = default;

std::vector<double> PanelToNodeTransfer::apply(const std::vector<double>& v) const {
  std::vector<double> out(weights_.size(), 0.0);
  for (size_t n = 0; n < weights_.size(); ++n)
    for (size_t m = 0; m < weights_[n].panel.size(); ++m)
      out[n] += weights_[n].w[m] * v.at(static_cast<size_t>(weights_[n].panel[m]));
  return out;
}

std::vector<Vec3> PanelToNodeTransfer::apply(const std::vector<Vec3>& v) const {
  std::vector<Vec3> out(weights_.size(), Vec3::Zero());
  for (size_t n = 0; n < weights_.size(); ++n)
    for (size_t m = 0; m < weights_[n].panel.size(); ++m)
      out[n] += weights_[n].w[m] * v.at(static_cast<size_t>(weights_[n].panel[m]));
  return out;
}

std::vector<Vec3> PanelToNodeTransfer::distribute(const std::vector<Vec3>& f) const {
  if (f.size() != column_sum_.size())
    throw std::invalid_argument("PanelToNodeTransfer::distribute: " + std::to_string(f.size()) +
                                " panel forces for " + std::to_string(column_sum_.size()) + " panels");
  std::vector<Vec3> out(weights_.size(), Vec3::Zero());
  for (size_t n = 0; n < weights_.size(); ++n)
    for (size_t m = 0; m < weights_[n].panel.size(); ++m) {
      const auto p = static_cast<size_t>(weights_[n].panel[m]);
      out[n] += (weights_[n].w[m] / column_sum_[p]) * f[p];
    }
  for (size_t p = 0; p < f.size(); ++p)
    if (nearest_node_[p] >= 0) out[static_cast<size_t>(nearest_node_[p])] += f[p];
  return out;
}

std::vector<double> natural_cubic_spline(const std::vector<double>& x, const std::vector<double>& y,
                                         const std::vector<double>& xs) {
  const size_t n = x.size();
  if (n != y.size() || n == 0)
    throw std::invalid_argument("natural_cubic_spline: x and y sizes differ or are empty");
  std::vector<double> out(xs.size());
  if (n == 1) {
    std::fill(out.begin(), out.end(), y[0]);
    return out;
  }
  // Second derivatives M_k with M_0 = M_{n-1} = 0 (tridiagonal, Thomas algorithm).
  std::vector<double> M(n, 0.0), c(n, 0.0), d(n, 0.0);
  for (size_t k = 1; k + 1 < n; ++k) {
    const double h0 = x[k] - x[k - 1], h1 = x[k + 1] - x[k];
    const double a = h0 / 6, b = (h0 + h1) / 3, cc = h1 / 6;
    const double r = (y[k + 1] - y[k]) / h1 - (y[k] - y[k - 1]) / h0;
    const double m = b - a * c[k - 1];
    c[k] = cc / m;
    d[k] = (r - a * d[k - 1]) / m;
  }
  for (size_t k = n - 2; k >= 1; --k) {
    M[k] = d[k] - c[k] * M[k + 1];
    if (k == 1) break;
  }
  for (size_t s = 0; s < xs.size(); ++s) {
    const double t = std::clamp(xs[s], x.front(), x.back());
    size_t k = static_cast<size_t>(std::upper_bound(x.begin(), x.end(), t) - x.begin());
    k = std::clamp<size_t>(k, 1, n - 1) - 1;
    const double h = x[k + 1] - x[k], A = (x[k + 1] - t) / h, B = (t - x[k]) / h;
    out[s] = A * y[k] + B * y[k + 1] + ((A * A * A - A) * M[k] + (B * B * B - B) * M[k + 1]) * h * h / 6.0;
  }
  return out;
}

StructuredGrid interpolate_flying_aero_grid(const StructuredGrid& mould_aero, const GridParameters& aero,
                                            const GridParameters& structure, const std::vector<Vec3>& disp) {
  const std::vector<double>&au = aero.u, &av = aero.v, &su = structure.u, &sv = structure.v;
  const int sni = static_cast<int>(su.size()), snj = static_cast<int>(sv.size());
  if (static_cast<int>(au.size()) != mould_aero.ni || static_cast<int>(av.size()) != mould_aero.nj ||
      static_cast<size_t>(sni * snj) != disp.size())
    throw std::invalid_argument("interpolate_flying_aero_grid: parameter and grid sizes disagree");
  StructuredGrid out = mould_aero;
  for (int c = 0; c < 3; ++c) {
    // Along u on every structures row, at the aero u values.
    std::vector<std::vector<double>> rows(static_cast<size_t>(snj));
    for (int j = 0; j < snj; ++j) {
      std::vector<double> y(static_cast<size_t>(sni));
      for (int i = 0; i < sni; ++i) y[static_cast<size_t>(i)] = disp[static_cast<size_t>(j * sni + i)][c];
      rows[static_cast<size_t>(j)] = natural_cubic_spline(su, y, au);
    }
    // Then along v for every aero column.
    for (int ia = 0; ia < mould_aero.ni; ++ia) {
      std::vector<double> y(static_cast<size_t>(snj));
      for (int j = 0; j < snj; ++j)
        y[static_cast<size_t>(j)] = rows[static_cast<size_t>(j)][static_cast<size_t>(ia)];
      const std::vector<double> col = natural_cubic_spline(sv, y, av);
      for (int ja = 0; ja < mould_aero.nj; ++ja) out.at(ia, ja)[c] += col[static_cast<size_t>(ja)];
    }
  }
  return out;
}

}  // namespace telltale::coupling
