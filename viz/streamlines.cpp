// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/streamlines.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>  // cross()

namespace telltale::viz {

namespace {

using Vec2 = Eigen::Vector2d;

// The cell (i0, j0) holding parameter (s, t) and the local coordinates in it, clamped.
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

// Per-panel data in parameter space: the tangential velocity as (ds/dtime, dt/dtime)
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
  const PanelField& f;
  const StreamlineOptions& o;

  // Unit direction of the parameter-space velocity; zero where the flow stalls.
  Vec2 direction(const Vec2& x) const {
    const Vec2 w = f.interpolate(f.w, x.x(), x.y());
    const double n = w.norm();
    if (n <= 0.0 || f.interpolate(f.speed, x.x(), x.y()) < o.min_speed_mps) return Vec2::Zero();
    return w / n;
  }

  bool inside(const Vec2& x) const {
    return x.x() >= 0.0 && x.x() <= g.ni - 1.0 && x.y() >= 0.0 && x.y() <= g.nj - 1.0;
  }

  // Largest lambda in [0, 1] with a + lambda (b - a) inside the parameter rectangle.
  double exit_fraction(const Vec2& a, const Vec2& b) const {
    double lambda = 1.0;
    const std::array<double, 2> hi = {g.ni - 1.0, g.nj - 1.0};
    for (int k = 0; k < 2; ++k) {
      const double d = b[k] - a[k];
      if (b[k] < 0.0 && d < 0.0) lambda = std::min(lambda, -a[k] / d);
      if (b[k] > hi[k] && d > 0.0) lambda = std::min(lambda, (hi[k] - a[k]) / d);
    }
    return std::clamp(lambda, 0.0, 1.0);
  }

  void add_point(Streamline& line, const Vec2& x) const {
    line.s.push_back(x.x());
    line.t.push_back(x.y());
    line.points_gff_m.push_back(surface_point(g, x.x(), x.y()) +
                                o.offset_m * surface_normal(g, x.x(), x.y()));
    line.speed_mps.push_back(f.interpolate(f.speed, x.x(), x.y()));
  }

  Streamline trace(Vec2 x) const {
    Streamline line;
    add_point(line, x);
    const double h = o.step_cells;
    for (int n = 0; n < o.max_steps; ++n) {
      const Vec2 k1 = direction(x);
      if (k1.isZero()) break;
      const Vec2 k2 = direction(x + 0.5 * h * k1);
      const Vec2 k3 = direction(x + 0.5 * h * k2);
      const Vec2 k4 = direction(x + h * k3);
      const Vec2 step = (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      if (step.norm() < 1e-3 * h) break;  // the directions cancel: a stagnation point
      const Vec2 next = x + step;
      if (!inside(next)) {  // leech, head, foot or (reversed flow) luff: end on the edge
        const double lambda = exit_fraction(x, next);
        if (lambda * step.norm() > 1e-9) add_point(line, x + lambda * step);  // not a repeat of x
        break;
      }
      x = next;
      add_point(line, x);
    }
    return line;
  }
};

}  // namespace

Vec3 surface_point(const StructuredGrid& g, double s, double t) {
  const CellPos c = locate(g.ni - 1, g.nj - 1, s, t);
  const Vec3& p00 = g.at(c.i0, c.j0);
  const Vec3& p10 = g.at(c.i0 + 1, c.j0);
  const Vec3& p01 = g.at(c.i0, c.j0 + 1);
  const Vec3& p11 = g.at(c.i0 + 1, c.j0 + 1);
  return (1 - c.ft) * ((1 - c.fs) * p00 + c.fs * p10) + c.ft * ((1 - c.fs) * p01 + c.fs * p11);
}

Vec3 surface_normal(const StructuredGrid& g, double s, double t) {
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

std::vector<Streamline> trace_streamlines(const StructuredGrid& grid, const std::vector<Vec3>& velocity,
                                          const StreamlineOptions& options) {
  if (grid.ni < 2 || grid.nj < 2 || grid.points_gff_m.size() != static_cast<std::size_t>(grid.ni * grid.nj)) {
    throw std::invalid_argument("trace_streamlines: grid " + std::to_string(grid.ni) + " x " +
                                std::to_string(grid.nj) + " with " +
                                std::to_string(grid.points_gff_m.size()) + " points, need ni, nj >= 2");
  }
  if (velocity.size() != static_cast<std::size_t>(grid.panel_count())) {
    throw std::invalid_argument("trace_streamlines: " + std::to_string(velocity.size()) +
                                " panel velocities, expected " + std::to_string(grid.panel_count()));
  }
  if (!(options.step_cells > 0.0) || options.seed_rows < 1) {
    throw std::invalid_argument("trace_streamlines: step_cells = " + std::to_string(options.step_cells) +
                                ", seed_rows = " + std::to_string(options.seed_rows) + ", need > 0 and >= 1");
  }
  const PanelField field = make_field(grid, velocity);
  const Tracer tracer{grid, field, options};
  std::vector<Streamline> lines;
  for (double fraction : options.seed_chord_fractions) {
    for (int k = 0; k < options.seed_rows; ++k) {
      const double t = (k + 0.5) / options.seed_rows * (grid.nj - 1);
      for (double f = fraction; f <= std::max(fraction, options.reseed_limit) + 1e-12;
           f += options.reseed_step) {
        Streamline line = tracer.trace(Vec2(std::clamp(f, 0.0, 1.0) * (grid.ni - 1), t));
        if (line.points_gff_m.size() >= 2) {
          lines.push_back(std::move(line));
          break;
        }
        if (!(options.reseed_step > 0.0)) break;
      }
    }
  }
  return lines;
}

}  // namespace telltale::viz
