// SPDX-License-Identifier: GPL-3.0-or-later
// The hull's lee topside separation (bodies/lee_topside.h; docs/bodies.md "The lee
// topside's separation").
#include "bodies/lee_topside.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "bodies/base_flow.h"

namespace telltale::bodies {
namespace {

using Edge = std::pair<int, int>;

Edge edge_of(int a, int b) {
  return {std::min(a, b), std::max(a, b)};
}

}  // namespace

std::vector<std::vector<int>> lee_topside_rows(const BodyMesh& mesh, const std::vector<Panel>& panels,
                                               const std::vector<int>& transom, int lee_sign) {
  const std::set<int> aft_face(transom.begin(), transom.end());
  std::vector<char> lee(panels.size(), 0);
  for (size_t k = 0; k < panels.size(); ++k)
    lee[k] = !aft_face.count(int(k)) && lee_sign * panels[k].normal.y() > 0.5;
  std::map<Edge, std::vector<int>> by_edge;
  for (int k = 0; k < mesh.panel_count(); ++k) {
    const auto& p = mesh.panels[size_t(k)];
    const int n = BodyMesh::corner_count(p);
    for (int c = 0; c < n; ++c) by_edge[edge_of(p[size_t(c)], p[size_t((c + 1) % n)])].push_back(k);
  }
  // Each lee panel's neighbours across its edge furthest aft and furthest forward (the
  // edges' mean x), when those are lee panels too.
  auto across = [&](int k, bool aft) {
    const auto& p = mesh.panels[size_t(k)];
    const int n = BodyMesh::corner_count(p);
    int best = -1;
    double bx = aft ? -1e300 : 1e300;
    for (int c = 0; c < n; ++c) {
      const int a = p[size_t(c)], b = p[size_t((c + 1) % n)];
      const double x = 0.5 * (mesh.vertices_gff_m[size_t(a)].x() + mesh.vertices_gff_m[size_t(b)].x());
      if (aft ? x <= bx : x >= bx) continue;
      bx = x;
      best = -1;
      for (int q : by_edge[edge_of(a, b)])
        if (q != k && lee[size_t(q)]) best = q;
    }
    return best;
  };
  std::vector<int> aft(panels.size(), -1);
  std::set<int> targets;
  double x0 = 1e300, x1 = -1e300;
  for (int k = 0; k < int(panels.size()); ++k) {
    if (!lee[size_t(k)]) continue;
    aft[size_t(k)] = across(k, true);
    targets.insert(aft[size_t(k)]);
    x0 = std::min(x0, panels[size_t(k)].centroid_gff_m.x());
    x1 = std::max(x1, panels[size_t(k)].centroid_gff_m.x());
  }
  // A row starts at a lee panel no other one leads to. A raked stem's panels lead down the
  // stem (their edge furthest aft is the lower one), so rows shorter than half the lee
  // side's length are the stem's, not the topside's.
  std::vector<std::vector<int>> rows;
  for (int k = 0; k < int(panels.size()); ++k) {
    if (!lee[size_t(k)] || targets.count(k)) continue;
    std::vector<int> row{k};
    std::set<int> seen{k};
    for (int q = aft[size_t(k)]; q >= 0 && !seen.count(q); q = aft[size_t(q)]) {
      row.push_back(q);
      seen.insert(q);
    }
    const double span =
        panels[size_t(row.back())].centroid_gff_m.x() - panels[size_t(row.front())].centroid_gff_m.x();
    if (row.size() >= 3 && span > 0.5 * (x1 - x0)) rows.push_back(std::move(row));
  }
  return rows;
}

LeeSeparation lee_topside_separation(const std::vector<std::vector<int>>& rows,
                                     const std::vector<Panel>& panels,
                                     const std::vector<Vec3>& velocity_gff_mps,
                                     SeparationCriterion criterion) {
  LeeSeparation out;
  for (const std::vector<int>& row : rows) {
    std::vector<double> s, u;
    // The attachment one panel ahead of the first centroid (the stem's).
    double arc = 0.5 * panels[size_t(row.front())].diameter_m;
    for (size_t q = 0; q < row.size(); ++q) {
      const Panel& p = panels[size_t(row[q])];
      if (q > 0) arc += (p.centroid_gff_m - panels[size_t(row[q - 1])].centroid_gff_m).norm();
      const Vec3& v = velocity_gff_mps[size_t(row[q])];
      s.push_back(arc);
      u.push_back((v - v.dot(p.normal) * p.normal).norm());
    }
    std::optional<double> at;
    std::string kind = "attached";
    if (criterion == SeparationCriterion::kStratford) {
      at = stratford_laminar_separation(s, u);
      if (at) kind = "stratford";
    } else {
      // The separation that lasts to the transom: a bubble behind the stem's peak that
      // reattaches is not the topside's line.
      const LayerSeparation l = boundary_layer_separation(s, u);
      if (l.final_s_m) at = l.final_s_m, kind = l.final_kind;
    }
    double x_sep = panels[size_t(row.back())].centroid_gff_m.x();
    for (size_t q = 0; q < row.size(); ++q) {
      if (!at || s[q] < *at) continue;
      out.panels.push_back(row[q]);
      if (q > 0 && s[q - 1] < *at) {
        const double f = (*at - s[q - 1]) / (s[q] - s[q - 1]);
        x_sep = (1.0 - f) * panels[size_t(row[q - 1])].centroid_gff_m.x() +
                f * panels[size_t(row[q])].centroid_gff_m.x();
      }
    }
    out.separation_x.push_back(x_sep);
    out.kind.push_back(kind);
  }
  return out;
}

BubbleSpec unfolded_base_flow_spec(const BodySolver& s, int body, const std::vector<int>& transom,
                                   const std::vector<int>& topside, int lee_sign, int modes, double speed_mps,
                                   bool outflow_only) {
  std::vector<int> region = transom;
  region.insert(region.end(), topside.begin(), topside.end());
  BubbleSpec b = base_flow_spec(s, body, region, modes, speed_mps, outflow_only);
  const auto& panels = s.panels(body);
  double a = 1e300, w = -1e300, x_t = 0.0;
  for (int k : transom) {
    const Vec3& c = panels[size_t(k)].centroid_gff_m;
    a = std::min(a, lee_sign * c.y());
    w = std::max(w, lee_sign * c.y());
    x_t += c.x() / double(transom.size());
  }
  std::vector<double> u;
  for (int k : transom) u.push_back(lee_sign * panels[size_t(k)].centroid_gff_m.y() - a);
  for (int k : topside) u.push_back(w - a + std::max(0.0, x_t - panels[size_t(k)].centroid_gff_m.x()));
  const auto [lo, hi] = std::minmax_element(u.begin(), u.end());
  for (size_t q = 0; q < u.size(); ++q)
    b.coordinates[q].x() = *hi > *lo ? 2.0 * (u[q] - *lo) / (*hi - *lo) - 1.0 : 0.0;
  return b;
}

}  // namespace telltale::bodies
