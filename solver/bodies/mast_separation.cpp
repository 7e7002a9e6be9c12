// SPDX-License-Identifier: GPL-3.0-or-later
// The mast's separation lines and their fixed point with the bubble's flow
// (bodies/mast_separation.h; docs/bodies.md "The separation line on the bubble's own flow").
#include "bodies/mast_separation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>

namespace telltale::bodies {
namespace {

constexpr double kDeg = 180.0 / M_PI;

// One side of the ring (sign * angle > 0), by angle from the stagnation line.
std::vector<std::pair<double, size_t>> side_of(const std::vector<std::pair<double, size_t>>& ring, int sign) {
  std::vector<std::pair<double, size_t>> side;
  for (const auto& e : ring)
    if (sign * e.first > 0.0) side.emplace_back(sign * e.first, e.second);
  std::sort(side.begin(), side.end());
  return side;
}

Vec3 tangential(const Vec3& v, const Vec3& n) {
  return v - v.dot(n) * n;
}

// Linear in the angle between the side's centroids (the end values beyond them).
template <class F>
double at_angle(const std::vector<std::pair<double, size_t>>& side, double theta, F value) {
  if (theta <= side.front().first) return value(side.front().second);
  for (size_t k = 1; k < side.size(); ++k)
    if (theta <= side[k].first) {
      const double f = (theta - side[k - 1].first) / (side[k].first - side[k - 1].first);
      return (1.0 - f) * value(side[k - 1].second) + f * value(side[k].second);
    }
  return value(side.back().second);
}

// Per body and panel: V_N = `outflow` on the bubble's panels, 0 elsewhere.
std::vector<std::vector<double>> outflow_on(const BodySolver& s, const BubbleSpec& b,
                                            const std::vector<double>& outflow) {
  std::vector<std::vector<double>> out(size_t(s.body_count()));
  for (int i = 0; i < s.body_count(); ++i) out[size_t(i)].assign(size_t(s.mesh(i).panel_count()), 0.0);
  for (size_t k = 0; k < b.panels.size(); ++k) out[size_t(b.body)][size_t(b.panels[k])] = outflow[k];
  return out;
}

// The flow's tangential velocity on the bubble's panels (spec order).
std::vector<Vec3> tangential_on(const BodySolver& s, const BubbleSpec& b, const BodySolution& flow) {
  std::vector<Vec3> t;
  for (int k : b.panels)
    t.push_back(tangential(flow.bodies[size_t(b.body)].velocity_gff_mps[size_t(k)],
                           s.panels(b.body)[size_t(k)].normal));
  return t;
}

// solve_with_bubble's summary of a CoupledBubble's last flow.
BubbleSolution bubble_solution(const BodySolver& s, const Vec3& onset, const BubbleSpec& b,
                               const CoupledBubble& cb, BodySolution flow) {
  BubbleSolution out;
  out.flow = std::move(flow);
  out.outflow_mps = cb.outflow_mps();
  out.cp_bubble = 1.0 - cb.bubble_speed_mps() * cb.bubble_speed_mps() / onset.squaredNorm();
  double sum = 0.0, area = 0.0;
  for (size_t k = 0; k < b.panels.size(); ++k) {
    if (std::abs(b.coordinates[k].x()) < b.recovery_u) continue;
    const double d = out.flow.bodies[size_t(b.body)].cp[size_t(b.panels[k])] - out.cp_bubble;
    const double a = s.panels(b.body)[size_t(b.panels[k])].area_m2;
    sum += d * d * a;
    area += a;
  }
  out.cp_rms_deviation = std::sqrt(sum / area);
  out.termination = BubbleSolution::Termination::kConverged;
  return out;
}

// The open wake on set lines whose speed it holds. Free-streamline: the speed is continuous
// at the separation point, so g(q) = (speed at the lines in the flow with q) - q = 0, by the
// secant method (g is smooth) from spec.set_speed_mps (the last flow's line speed). The
// sensitivities do not depend on q: one solve per mode for all the trials (the body alone's
// linear model is exact), then one solve per trial for the flow.
template <class LineSpeed>
BubbleSolution open_wake_at_line_speed(const BodySolver& solver, const Vec3& onset, BubbleSpec spec,
                                       LineSpeed line_speed, int max_solves, int& solves) {
  CoupledBubble cb(solver, onset, spec);
  const std::vector<double> no_offset(spec.panels.size(), 0.0);
  BodySolution now = solver.solve(onset, outflow_on(solver, spec, cb.outflow_mps()));
  auto g = [&](double q) {
    cb.set_condition(no_offset, q);
    cb.update(tangential_on(solver, spec, now));
    now = solver.solve(onset, outflow_on(solver, spec, cb.outflow_mps()));
    ++solves;
    return line_speed(now) - q;
  };
  double qa = spec.set_speed_mps, ga = g(qa);
  double qb = qa + ga, gb = g(qb);
  for (int k = 2; k < max_solves && std::abs(gb) > 1e-8 * onset.norm() && gb != ga; ++k) {
    const double q = std::max(0.05 * onset.norm(), qb - gb * (qb - qa) / (gb - ga));
    qa = qb, ga = gb;
    qb = q, gb = g(q);
  }
  return bubble_solution(solver, onset, spec, cb, std::move(now));
}

}  // namespace

double angle_from_stagnation(const Vec3& n, const Vec3& along) {
  const Vec3 across = Vec3::UnitZ().cross(along);
  return std::atan2(n.dot(across), -n.dot(along));
}

std::vector<std::pair<double, size_t>> mast_ring(const std::vector<Vec3>& c, const std::vector<Vec3>& n,
                                                 double z, const Vec3& along) {
  double dz = 1e300, z_ring = z;  // one ring: the lower of two at the same distance
  for (size_t p = 0; p < c.size(); ++p) {
    const double d = std::abs(c[p].z() - z);
    if (std::abs(n[p].z()) < 1e-6 && (d < dz - 1e-9 || (d <= dz + 1e-9 && c[p].z() < z_ring - 1e-9))) {
      dz = std::min(dz, d);
      z_ring = c[p].z();
    }
  }
  std::vector<std::pair<double, size_t>> ring;
  for (size_t p = 0; p < c.size(); ++p)
    if (std::abs(n[p].z()) < 1e-6 && std::abs(c[p].z() - z_ring) < 1e-9)
      ring.emplace_back(angle_from_stagnation(n[p], along), p);
  std::sort(ring.begin(), ring.end());
  return ring;
}

std::optional<double> ring_separation(const std::vector<std::pair<double, size_t>>& ring,
                                      const std::vector<Vec3>& c, const std::vector<Vec3>& n,
                                      const std::vector<Vec3>& v, int sign, SeparationCriterion criterion,
                                      std::string& kind, const boundary_layer::Options& layer) {
  const auto side = side_of(ring, sign);
  if (side.empty()) return std::nullopt;
  Vec3 centre = Vec3::Zero();
  for (const auto& e : ring) centre += c[e.second];
  centre /= double(ring.size());
  std::vector<double> s, u, theta;
  // from the stagnation line: the first centroid's angle on the ring's radius, then chords
  double arc = side.front().first * (c[side.front().second] - centre).norm();
  Vec3 prev = c[side.front().second];
  for (const auto& [t, p] : side) {
    arc += (c[p] - prev).norm();
    prev = c[p];
    s.push_back(arc);
    u.push_back(tangential(v[p], n[p]).norm());
    theta.push_back(t);
  }
  std::optional<double> at;
  if (criterion == SeparationCriterion::kBoundaryLayer) {
    const LayerSeparation l = boundary_layer_separation(s, u, layer);
    at = l.first_s_m;  // the bubble's start
    kind = l.first_kind;
  } else {
    at = stratford_laminar_separation(s, u);
  }
  if (!at) return std::nullopt;
  if (*at <= s.front()) return *at / s.front() * theta.front();
  for (size_t k = 1; k < s.size(); ++k)
    if (*at <= s[k]) return theta[k - 1] + (*at - s[k - 1]) / (s[k] - s[k - 1]) * (theta[k] - theta[k - 1]);
  return theta.back();
}

void SeparationIteration::validate(Validator& v) const {
  v.in_range("separation_iteration.relaxation", relaxation, 0.05, 1.0);
  v.in_range("separation_iteration.tolerance_deg", tolerance_deg, 1e-6, 10.0, " deg");
  v.in_range("separation_iteration.max_iterations", double(max_iterations), 1.0, 200.0);
  v.in_range("separation_iteration.cp_bubble", cp_bubble, -10.0, 0.99);
  v.in_range("separation_iteration.modes_u", double(modes_u), 1.0, 20.0);
  v.in_range("separation_iteration.modes_v", double(modes_v), 1.0, 20.0);
  v.in_range("separation_iteration.edge_exponent", edge_exponent, 0.0, 2.0);
  v.in_range("separation_iteration.max_pressure_solves", double(max_pressure_solves), 2.0, 200.0);
  if (set_lines_rad)
    for (int side = 0; side < 2; ++side)
      v.in_range(
          side == 0 ? "separation_iteration.set_lines_rad[0]" : "separation_iteration.set_lines_rad[1]",
          (*set_lines_rad)[size_t(side)], 0.1, M_PI - 0.1, " rad");
  v.require(region != LeeRegion::kOpenWake || pressure != BubblePressure::kFree,
            "separation_iteration.pressure = free, violated constraint: an open wake's pressure is the "
            "lines' or set (with net outflow free any uniform outflow would do)");
}

SeparationFixedPoint mast_separation_fixed_point(const BodySolver& solver, int body, const Vec3& onset,
                                                 const Vec3& axis_point, double z_ring, double z_top,
                                                 const SeparationIteration& o) {
  Validator val;
  o.validate(val);
  val.positive("bodies.onset speed", onset.norm(), " m/s");
  val.throw_if_any();
  const Vec3 along = Vec3(onset.x(), onset.y(), 0.0).normalized();
  std::vector<Vec3> c, n;
  for (const Panel& p : solver.panels(body)) {
    c.push_back(p.centroid_gff_m);
    n.push_back(p.normal);
  }
  const auto ring = mast_ring(c, n, z_ring, along);
  const std::array<std::vector<std::pair<double, size_t>>, 2> sides{side_of(ring, -1), side_of(ring, 1)};
  SeparationFixedPoint out;
  // The lines of a flow; a side not reached keeps `keep`'s.
  auto lines = [&](const BodyResult& r, const std::array<double, 2>& keep, std::array<bool, 2>& reached) {
    std::array<double, 2> t = keep;
    for (int side = 0; side < 2; ++side) {
      const auto at = ring_separation(ring, c, n, r.velocity_gff_mps, side == 0 ? -1 : 1,
                                      SeparationCriterion::kBoundaryLayer, out.kind[size_t(side)], o.layer);
      reached[size_t(side)] = at.has_value();
      if (at) t[size_t(side)] = *at;
    }
    return t;
  };
  // The mean speed at the two lines of a flow.
  auto line_speed = [&](const BodyResult& r, const std::array<double, 2>& t) {
    double q = 0.0;
    for (int side = 0; side < 2; ++side)
      q += 0.5 * at_angle(sides[size_t(side)], t[size_t(side)],
                          [&](size_t p) { return tangential(r.velocity_gff_mps[p], n[p]).norm(); });
    return q;
  };
  const BodySolution wall = solver.solve(onset);
  std::array<bool, 2> reached{false, false};
  std::array<double, 2> theta = lines(wall.bodies[size_t(body)], {M_PI / 2, M_PI / 2}, reached);
  out.potential_rad = theta;
  if (!o.set_lines_rad && (!reached[0] || !reached[1])) {  // set lines need no layer
    out.message = "mast separation: the layer on the wall flow does not separate on both sides";
    out.separation_rad = theta;
    return out;
  }
  if (o.set_lines_rad) theta = *o.set_lines_rad;
  const BodyResult* flow = &wall.bodies[size_t(body)];
  // Per side a bracket of the fixed point: a line whose layer separates behind it (next >
  // theta) is a lower bound, one whose layer separates ahead of it an upper bound. The map
  // next(theta) jumps (a layer that reaches the line attached runs on to the closure zone's
  // recovery), so a relaxed step that leaves the bracket is replaced by its middle.
  std::array<double, 2> lo{-1e300, -1e300}, hi{1e300, 1e300};
  for (out.iterations = 1; out.iterations <= o.max_iterations; ++out.iterations) {
    BubbleSpec spec = mast_lee_bubble(solver, body, onset, axis_point, theta, z_top);
    spec.modes_u = o.modes_u;
    spec.modes_v = o.modes_v;
    spec.edge_exponent = o.edge_exponent;
    if (o.pressure == BubblePressure::kSeparationLine) {
      spec.set_speed_mps = line_speed(*flow, theta);
    } else if (o.pressure == BubblePressure::kSet) {
      spec.set_speed_mps = onset.norm() * std::sqrt(1.0 - o.cp_bubble);
    }
    out.history_rad.push_back(theta);
    if (o.region == LeeRegion::kOpenWake) {
      spec.net_zero = false;     // the wake's fluid leaves downstream
      spec.recovery_u = 0.0;     // no closure on the body: the pressure held to the rear line
      spec.outflow_only = true;  // a wake source only blows out (Parkinson & Jandali's sources)
    }
    if (o.region == LeeRegion::kOpenWake && o.pressure == BubblePressure::kSeparationLine) {
      out.bubble = open_wake_at_line_speed(
          solver, onset, spec,
          [&](const BodySolution& f) { return line_speed(f.bodies[size_t(body)], theta); },
          o.max_pressure_solves, out.pressure_solves);
    } else {
      out.bubble = solve_with_bubble(solver, onset, spec);
    }
    flow = &out.bubble.flow.bodies[size_t(body)];
    if (o.set_lines_rad) {  // the lines are set: no layer, no iteration
      out.converged = true;
      break;
    }
    const std::array<double, 2> next = lines(*flow, theta, reached);
    if (!reached[0] || !reached[1]) {
      out.message = "mast separation: the layer on the bubble's flow does not separate on the " +
                    std::string(!reached[0] ? "port" : "starboard") + " side (iteration " +
                    std::to_string(out.iterations) + ")";
      break;
    }
    bool done = true;
    for (size_t side = 0; side < 2; ++side) {
      const double d = next[side] - theta[side];
      out.residual_rad[side] = d;
      (d > 0.0 ? lo : hi)[side] = theta[side];
      out.bracket_rad[side] = hi[side] - lo[side];
      if (std::abs(d) * kDeg <= o.tolerance_deg || out.bracket_rad[side] * kDeg <= o.tolerance_deg) continue;
      done = false;
      const double step = theta[side] + o.relaxation * d;
      theta[side] = step > lo[side] && step < hi[side] ? step : 0.5 * (lo[side] + hi[side]);
    }
    if (done) {
      out.converged = true;
      const double r = std::max(std::abs(out.residual_rad[0]), std::abs(out.residual_rad[1])) * kDeg;
      if (r > o.tolerance_deg) {
        std::ostringstream os;
        os << "mast separation: the bracket closed on a jump of the layer's line (residual " << r << " deg)";
        out.message = os.str();
      }
      break;
    }
  }
  out.iterations = std::min(out.iterations, o.max_iterations);
  if (!out.converged && out.message.empty()) {
    std::ostringstream os;
    os << "mast separation: the lines still moved after " << o.max_iterations
       << " iterations, violated constraint: change <= " << o.tolerance_deg << " deg";
    out.message = os.str();
  }
  out.separation_rad = out.history_rad.empty() ? theta : out.history_rad.back();
  out.line_speed_mps = line_speed(*flow, out.separation_rad);
  // Cp at the rear, between the two sides' last centroids.
  const size_t a = sides[0].back().second, b = sides[1].back().second;
  const double ta = M_PI - sides[0].back().first, tb = M_PI - sides[1].back().first;
  out.cp_base = (flow->cp[a] * tb + flow->cp[b] * ta) / (ta + tb);
  if (!out.history_rad.empty()) {
    const BubbleSpec last = mast_lee_bubble(solver, body, onset, axis_point, out.separation_rad, z_top);
    for (size_t k = 0; k < last.panels.size() && k < out.bubble.outflow_mps.size(); ++k)
      out.net_outflow_m3ps += out.bubble.outflow_mps[k] * solver.panels(body)[size_t(last.panels[k])].area_m2;
  }
  return out;
}

}  // namespace telltale::bodies
