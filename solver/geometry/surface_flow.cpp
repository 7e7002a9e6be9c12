// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometry/surface_flow.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>  // cross()

#include "core/validation.h"

namespace telltale::geometry {

std::string to_string(FlowStop stop) {
  switch (stop) {
    case FlowStop::kLeech:
      return "leech";
    case FlowStop::kHead:
      return "head";
    case FlowStop::kFoot:
      return "foot";
    case FlowStop::kLuff:
      return "luff";
    case FlowStop::kStagnation:
      return "stagnation";
    case FlowStop::kStepLimit:
      return "step_limit";
  }
  return "?";
}

namespace {

using Vec2 = Eigen::Vector2d;

// Parameter value <-> grid index coordinate along one direction (piecewise linear
// between the node lines; exactly x * cells for the index fractions).
double to_index(const std::vector<double>& nodes, int cells, double x) {
  if (nodes.empty()) return std::clamp(x, 0.0, 1.0) * cells;
  x = std::clamp(x, 0.0, 1.0);
  const auto it = std::upper_bound(nodes.begin(), nodes.end(), x);
  const int k = std::clamp(static_cast<int>(it - nodes.begin()) - 1, 0, cells - 1);
  return k + (x - nodes[size_t(k)]) / (nodes[size_t(k) + 1] - nodes[size_t(k)]);
}
double from_index(const std::vector<double>& nodes, int cells, double s) {
  if (nodes.empty()) return s / cells;
  const int k = std::clamp(static_cast<int>(std::floor(s)), 0, cells - 1);
  return nodes[size_t(k)] + (s - k) * (nodes[size_t(k) + 1] - nodes[size_t(k)]);
}

// The cell (i0, j0) holding index coordinate (s, t) and the local coordinates in it, clamped.
struct CellPos {
  int i0, j0;
  double fs, ft;
};
CellPos locate(int cells_i, int cells_j, double s, double t) {
  s = std::clamp(s, 0.0, static_cast<double>(cells_i));
  t = std::clamp(t, 0.0, static_cast<double>(cells_j));
  const int i0 = std::min(static_cast<int>(std::floor(s)), cells_i - 1);
  const int j0 = std::min(static_cast<int>(std::floor(t)), cells_j - 1);
  return {i0, j0, s - i0, t - j0};
}

Vec3 point_at(const StructuredGrid& g, double s, double t) {
  const CellPos c = locate(g.ni - 1, g.nj - 1, s, t);
  const Vec3& p00 = g.at(c.i0, c.j0);
  const Vec3& p10 = g.at(c.i0 + 1, c.j0);
  const Vec3& p01 = g.at(c.i0, c.j0 + 1);
  const Vec3& p11 = g.at(c.i0 + 1, c.j0 + 1);
  return (1 - c.ft) * ((1 - c.fs) * p00 + c.fs * p10) + c.ft * ((1 - c.fs) * p01 + c.fs * p11);
}

// Unit dP/ds x dP/dt: the same direction as dP/du x dP/dv (u, v increase with s, t).
Vec3 normal_at(const StructuredGrid& g, double s, double t) {
  const CellPos c = locate(g.ni - 1, g.nj - 1, s, t);
  const Vec3& p00 = g.at(c.i0, c.j0);
  const Vec3& p10 = g.at(c.i0 + 1, c.j0);
  const Vec3& p01 = g.at(c.i0, c.j0 + 1);
  const Vec3& p11 = g.at(c.i0 + 1, c.j0 + 1);
  Vec3 n =
      ((1 - c.ft) * (p10 - p00) + c.ft * (p11 - p01)).cross((1 - c.fs) * (p01 - p00) + c.fs * (p11 - p10));
  if (n.norm() <= 1e-12) n = (p11 - p00).cross(p01 - p10);  // a collapsed edge: the diagonals
  const double len = n.norm();
  return len > 0.0 ? Vec3(n / len) : Vec3::Zero();
}

// Per-panel data in index space: the tangential velocity as (ds/dtime, dt/dtime)
// [cells/s] and its physical speed [m/s].
struct PanelField {
  int pi = 0, pj = 0;
  std::vector<Vec2> w;
  std::vector<double> speed;

  // Bilinear between panel centres (s, t) = (i + 1/2, j + 1/2); constant beyond the
  // outermost centres (half a panel at each edge).
  template <typename T>
  T interpolate(const std::vector<T>& v, double s, double t) const {
    const double u = std::clamp(s - 0.5, 0.0, std::max(0.0, pi - 1.0));
    const double q = std::clamp(t - 0.5, 0.0, std::max(0.0, pj - 1.0));
    const int i0 = pi > 1 ? std::min(static_cast<int>(u), pi - 2) : 0;
    const int j0 = pj > 1 ? std::min(static_cast<int>(q), pj - 2) : 0;
    const int i1 = std::min(i0 + 1, pi - 1), j1 = std::min(j0 + 1, pj - 1);
    const double a = u - i0, b = q - j0;
    auto at = [&](int i, int j) { return v[static_cast<std::size_t>(j * pi + i)]; };
    return (1 - b) * ((1 - a) * at(i0, j0) + a * at(i1, j0)) + b * ((1 - a) * at(i0, j1) + a * at(i1, j1));
  }
};

PanelField make_field(const StructuredGrid& g, const std::vector<Vec3>& velocity) {
  PanelField f;
  f.pi = g.panels_i();
  f.pj = g.panels_j();
  f.w.resize(velocity.size());
  f.speed.resize(velocity.size());
  for (int j = 0; j < f.pj; ++j) {
    for (int i = 0; i < f.pi; ++i) {
      const std::size_t p = static_cast<std::size_t>(j * f.pi + i);
      // Mean tangents of the panel: dP/ds and dP/dt [m per cell].
      const Vec3 a = 0.5 * ((g.at(i + 1, j) - g.at(i, j)) + (g.at(i + 1, j + 1) - g.at(i, j + 1)));
      const Vec3 b = 0.5 * ((g.at(i, j + 1) - g.at(i, j)) + (g.at(i + 1, j + 1) - g.at(i + 1, j)));
      Vec3 n = a.cross(b);
      const double nn = n.norm();
      if (nn <= 0.0) {  // collapsed panel (a sail's head point): no flow through it
        f.w[p] = Vec2::Zero();
        f.speed[p] = 0.0;
        continue;
      }
      n /= nn;
      const Vec3 vt = velocity[p] - velocity[p].dot(n) * n;  // onto the tangent plane
      // Least squares a ws + b wt = vt (exact: vt lies in the plane of a and b).
      const double aa = a.dot(a), ab = a.dot(b), bb = b.dot(b);
      const double det = aa * bb - ab * ab;
      const double ra = a.dot(vt), rb = b.dot(vt);
      f.w[p] = Vec2((bb * ra - ab * rb) / det, (aa * rb - ab * ra) / det);
      f.speed[p] = vt.norm();
    }
  }
  return f;
}

struct Tracer {
  const StructuredGrid& g;
  const GridParameters& params;
  const PanelField& f;
  const TraceOptions& o;
  double normal_sign;  // +1 windward, -1 leeward

  // Unit direction of the index-space velocity; zero where the flow stalls.
  Vec2 direction(const Vec2& x) const {
    const Vec2 w = f.interpolate(f.w, x.x(), x.y());
    const double n = w.norm();
    if (n <= 0.0 || f.interpolate(f.speed, x.x(), x.y()) < o.min_speed_mps) return Vec2::Zero();
    return w / n;
  }

  bool inside(const Vec2& x) const {
    return x.x() >= 0.0 && x.x() <= g.ni - 1.0 && x.y() >= 0.0 && x.y() <= g.nj - 1.0;
  }

  // Largest lambda in [0, 1] with a + lambda (b - a) inside the index rectangle, and the
  // edge that limits it.
  double exit_fraction(const Vec2& a, const Vec2& b, FlowStop& edge) const {
    double lambda = 1.0;
    const std::array<double, 2> hi = {g.ni - 1.0, g.nj - 1.0};
    const std::array<FlowStop, 2> low_edge = {FlowStop::kLuff, FlowStop::kFoot};
    const std::array<FlowStop, 2> high_edge = {FlowStop::kLeech, FlowStop::kHead};
    for (int k = 0; k < 2; ++k) {
      const double d = b[k] - a[k];
      if (b[k] < 0.0 && d < 0.0 && -a[k] / d <= lambda) {
        lambda = -a[k] / d;
        edge = low_edge[size_t(k)];
      }
      if (b[k] > hi[size_t(k)] && d > 0.0 && (hi[size_t(k)] - a[k]) / d <= lambda) {
        lambda = (hi[size_t(k)] - a[k]) / d;
        edge = high_edge[size_t(k)];
      }
    }
    return std::clamp(lambda, 0.0, 1.0);
  }

  void add_point(FlowLine& line, const Vec2& x) const {
    const Vec3 p = point_at(g, x.x(), x.y());
    line.s_m.push_back(line.points_gff_m.empty() ? 0.0
                                                 : line.s_m.back() + (p - line.points_gff_m.back()).norm());
    line.u.push_back(from_index(params.u, g.ni - 1, x.x()));
    line.v.push_back(from_index(params.v, g.nj - 1, x.y()));
    line.points_gff_m.push_back(p);
    line.normal_gff.push_back(normal_sign * normal_at(g, x.x(), x.y()));
    line.speed_mps.push_back(f.interpolate(f.speed, x.x(), x.y()));
  }

  FlowLine trace(Vec2 x) const {
    FlowLine line;
    add_point(line, x);
    const double h = o.step_cells;
    line.stop = FlowStop::kStepLimit;
    for (int n = 0; n < o.max_steps; ++n) {
      const Vec2 k1 = direction(x);
      if (k1.isZero()) {
        line.stop = FlowStop::kStagnation;
        break;
      }
      const Vec2 k2 = direction(x + 0.5 * h * k1);
      const Vec2 k3 = direction(x + 0.5 * h * k2);
      const Vec2 k4 = direction(x + h * k3);
      const Vec2 step = (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      if (step.norm() < 1e-3 * h) {  // the directions cancel: a stagnation point
        line.stop = FlowStop::kStagnation;
        break;
      }
      const Vec2 next = x + step;
      if (!inside(next)) {  // leech, head, foot or (reversed flow) luff: end on the edge
        const double lambda = exit_fraction(x, next, line.stop);
        if (lambda * step.norm() > 1e-9) add_point(line, x + lambda * step);  // not a repeat of x
        break;
      }
      x = next;
      add_point(line, x);
    }
    return line;
  }
};

bool increasing_unit(const std::vector<double>& x, int n) {
  if (static_cast<int>(x.size()) != n || x.front() != 0.0 || x.back() != 1.0) return false;
  for (size_t k = 1; k < x.size(); ++k)
    if (!(x[k] > x[k - 1])) return false;
  return true;
}

}  // namespace

void validate(const StructuredGrid& g, const GridParameters& params) {
  Validator v;
  v.require(g.ni >= 2 && g.nj >= 2 && g.points_gff_m.size() == static_cast<std::size_t>(g.ni) * g.nj,
            "surface grid = " + std::to_string(g.ni) + " x " + std::to_string(g.nj) + " with " +
                std::to_string(g.points_gff_m.size()) +
                " points, violated constraint: ni, nj >= 2, ni*nj points");
  const bool index = params.u.empty() && params.v.empty();
  v.require(index || (v.ok() && increasing_unit(params.u, g.ni) && increasing_unit(params.v, g.nj)),
            "surface parameters: " + std::to_string(params.u.size()) + " u and " +
                std::to_string(params.v.size()) + " v values, violated constraint: none, or " +
                std::to_string(g.ni) + " u and " + std::to_string(g.nj) + " v values increasing from 0 to 1");
  v.throw_if_any();
}

Vec3 surface_point(const StructuredGrid& g, const GridParameters& params, double u, double v) {
  validate(g, params);
  return point_at(g, to_index(params.u, g.ni - 1, u), to_index(params.v, g.nj - 1, v));
}

Vec3 surface_normal(const StructuredGrid& g, const GridParameters& params, double u, double v) {
  validate(g, params);
  return normal_at(g, to_index(params.u, g.ni - 1, u), to_index(params.v, g.nj - 1, v));
}

std::vector<FlowLine> trace_surface_flow(const StructuredGrid& grid, const GridParameters& params, Face face,
                                         const std::vector<Vec3>& velocity,
                                         const std::vector<FlowSeed>& seeds, const TraceOptions& options) {
  validate(grid, params);
  Validator v;
  v.require(velocity.size() == static_cast<std::size_t>(grid.panel_count()),
            "panel velocities = " + std::to_string(velocity.size()) +
                ", violated constraint: one per panel (" + std::to_string(grid.panel_count()) + ")");
  v.positive("step_cells", options.step_cells);
  v.require(options.max_steps >= 1,
            "max_steps = " + std::to_string(options.max_steps) + ", violated constraint: max_steps >= 1");
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    v.in_range("seeds[" + std::to_string(k) + "].u", seeds[k].u, 0.0, 1.0);
    v.in_range("seeds[" + std::to_string(k) + "].v", seeds[k].v, 0.0, 1.0);
  }
  v.throw_if_any();
  const PanelField field = make_field(grid, velocity);
  const Tracer tracer{grid, params, field, options, face == Face::kWindward ? 1.0 : -1.0};
  std::vector<FlowLine> lines;
  lines.reserve(seeds.size());
  for (const FlowSeed& s : seeds)
    lines.push_back(
        tracer.trace(Vec2(to_index(params.u, grid.ni - 1, s.u), to_index(params.v, grid.nj - 1, s.v))));
  return lines;
}

}  // namespace telltale::geometry
