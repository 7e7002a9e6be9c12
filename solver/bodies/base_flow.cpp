// SPDX-License-Identifier: GPL-3.0-or-later
// The hull's base flow (bodies/base_flow.h; docs/bodies.md "The hull's base flow").
#include "bodies/base_flow.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace telltale::bodies {

std::vector<int> transom_panels(const std::vector<Panel>& panels) {
  const double cos_limit = std::cos(25.0 * M_PI / 180.0);
  std::vector<int> out;
  for (size_t k = 0; k < panels.size(); ++k)
    if (panels[k].normal.x() >= cos_limit) out.push_back(int(k));
  return out;
}

std::vector<int> edge_band(const BodyMesh& mesh, const std::vector<Panel>& panels,
                           const std::vector<int>& region, double fraction) {
  std::vector<Vec3> corners;  // the region's
  double z0 = 1e300, z1 = -1e300;
  for (int k : region) {
    const auto& p = mesh.panels[size_t(k)];
    for (int c = 0; c < BodyMesh::corner_count(p); ++c) {
      corners.push_back(mesh.vertices_gff_m[size_t(p[size_t(c)])]);
      z0 = std::min(z0, corners.back().z()), z1 = std::max(z1, corners.back().z());
    }
  }
  const double band = fraction * (z1 - z0);
  const std::set<int> in(region.begin(), region.end());
  std::vector<int> out;
  for (int k = 0; k < int(panels.size()); ++k) {
    if (in.count(k)) continue;
    double d = 1e300;
    for (const Vec3& c : corners) d = std::min(d, (panels[size_t(k)].centroid_gff_m - c).norm());
    if (d <= band) out.push_back(k);
  }
  return out;
}

BubbleSpec base_flow_spec(const BodySolver& s, int body, const std::vector<int>& region, int modes,
                          double speed_mps, bool outflow_only) {
  BubbleSpec b;
  b.body = body;
  b.panels = region;
  b.modes_u = b.modes_v = modes;
  b.recovery_u = 0.0;  // the condition on every panel: the recovery is downstream, in the wake
  b.net_zero = false;
  b.outflow_only = outflow_only;
  b.set_speed_mps = speed_mps;
  double y0 = 1e300, y1 = -1e300, z0 = 1e300, z1 = -1e300;
  for (int k : region) {
    const Vec3& c = s.panels(body)[size_t(k)].centroid_gff_m;
    y0 = std::min(y0, c.y()), y1 = std::max(y1, c.y()), z0 = std::min(z0, c.z()), z1 = std::max(z1, c.z());
  }
  auto map = [](double x, double a, double c) { return c > a ? 2.0 * (x - a) / (c - a) - 1.0 : 0.0; };
  for (int k : region) {
    const Vec3& c = s.panels(body)[size_t(k)].centroid_gff_m;
    b.coordinates.emplace_back(map(c.y(), y0, y1), map(c.z(), z0, z1));
  }
  return b;
}

namespace {

// Area-weighted mean of |V|^2 over `panels` of body `b` in `flow`.
double mean_speed2(const BodySolver& s, int b, const BodySolution& flow, const std::vector<int>& panels) {
  double a = 0.0, sum = 0.0;
  for (int k : panels) {
    const double dS = s.panels(b)[size_t(k)].area_m2;
    sum += flow.bodies[size_t(b)].velocity_gff_mps[size_t(k)].squaredNorm() * dS;
    a += dS;
  }
  return sum / a;
}

std::vector<Vec3> tangential(const BodySolver& s, int b, const BodySolution& flow,
                             const std::vector<int>& panels) {
  std::vector<Vec3> t;
  for (int k : panels) {
    const Vec3& v = flow.bodies[size_t(b)].velocity_gff_mps[size_t(k)];
    const Vec3& n = s.panels(b)[size_t(k)].normal;
    t.push_back(v - v.dot(n) * n);
  }
  return t;
}

}  // namespace

BaseFlowSolution solve_with_base_flow(const BodySolver& s, int body, const Vec3& onset,
                                      const BaseFlowOptions& o) {
  Validator v;
  v.in_range("base_flow body", double(body), 0.0, double(s.body_count() - 1));
  v.positive("bodies.onset speed", onset.norm(), " m/s");
  v.in_range("hull.base_flow_cp", o.cp, -3.0, 1.0);
  v.throw_if_any();
  BaseFlowSolution out;
  out.panels = transom_panels(s.panels(body));
  v.require(!out.panels.empty(),
            "hull.base_flow: 0 transom panels, violated constraint: a transom (panels "
            "facing aft within 25 deg of +X)");
  v.throw_if_any();
  out.edge = edge_band(s.mesh(body), s.panels(body), out.panels, o.edge_band);
  v.require(!out.edge.empty(), "hull.base_flow_edge_band = " + std::to_string(o.edge_band) +
                                   ", violated constraint: at least one panel within the band");
  v.throw_if_any();
  const double U2 = onset.squaredNorm();
  double q2 = o.pressure == BasePressure::kSet ? (1.0 - o.cp) * U2 : U2;  // kEdge starts from Cp 0
  v.positive("the base speed^2 (1 - base_flow_cp) U^2", q2, " m^2/s^2");
  v.throw_if_any();
  CoupledBubble bubble(s, onset, base_flow_spec(s, body, out.panels, o.modes, std::sqrt(q2), o.outflow_only));
  std::vector<std::vector<double>> vn(size_t(s.body_count()));
  for (int i = 0; i < s.body_count(); ++i) vn[size_t(i)].assign(size_t(s.mesh(i).panel_count()), 0.0);
  auto apply = [&]() {
    for (size_t q = 0; q < out.panels.size(); ++q)
      vn[size_t(body)][size_t(out.panels[q])] = bubble.outflow_mps()[q];
    out.flow = s.solve(onset, vn);
  };
  const std::vector<double> offset(out.panels.size(), 0.0);
  apply();  // the start: a uniform outflow at q_b
  // The flow with the base held at speed q, and g(q) = (the edge's speed in it) - q.
  auto held_at = [&](double q) {
    bubble.set_condition(offset, q);
    bubble.update(tangential(s, body, out.flow, out.panels), 1.0);
    apply();
    ++out.iterations;
    return std::sqrt(mean_speed2(s, body, out.flow, out.edge)) - q;
  };
  const double U = std::sqrt(U2);
  if (o.pressure == BasePressure::kSet) {
    (void)held_at(std::sqrt(q2));  // the model is linear in the modes: one update is its minimum
    out.converged = true;
  } else {
    // The edge's speed falls steeply as the base's rises (less outflow: the flow still turns
    // the corner, suction; more: it is pushed out and slowed), about -2.6 on the 848-panel
    // hull, so taking q from the edge again and again diverges in oscillation: g(q) = 0 by
    // the secant method instead (g is smooth and nearly linear: a few solves).
    double qa = std::sqrt(q2), ga = held_at(qa);
    double qb = qa + ga, gb = held_at(qb);
    out.converged = std::abs(gb) <= 1e-8 * U;
    while (!out.converged && out.iterations < 100 && gb != ga) {
      const double q = qb - gb * (qb - qa) / (gb - ga);
      qa = qb, ga = gb;
      qb = q, gb = held_at(q);
      out.converged = std::abs(gb) <= 1e-8 * U;
    }
  }
  out.cp_base = 1.0 - bubble.bubble_speed_mps() * bubble.bubble_speed_mps() / U2;
  out.cp_edge = 1.0 - mean_speed2(s, body, out.flow, out.edge) / U2;
  out.outflow_mps = bubble.outflow_mps();
  double a = 0.0, sum = 0.0;
  for (size_t q = 0; q < out.panels.size(); ++q) {
    const Panel& p = s.panels(body)[size_t(out.panels[q])];
    const double d = out.flow.bodies[size_t(body)].cp[size_t(out.panels[q])] - out.cp_base;
    sum += d * d * p.area_m2;
    a += p.area_m2;
    out.net_outflow_m3ps += out.outflow_mps[q] * p.area_m2;
  }
  out.cp_rms_deviation = std::sqrt(sum / a);
  return out;
}

}  // namespace telltale::bodies
