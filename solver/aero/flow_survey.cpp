// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/flow_survey.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>  // cross()

namespace telltale::aero {

FlowSurveySettings FlowSurveySettings::from(const Options& o) {
  FlowSurveySettings s;
  s.seeds_per_height = o.flow_survey_seeds_per_height;
  s.slice_height_fraction = o.flow_survey_slice_height_fraction;
  s.volume_levels = o.flow_survey_volume_levels;
  return s;
}

bool TraceBox::contains(const Vec3& p) const {
  return (p.array() >= lo.array()).all() && (p.array() <= hi.array()).all();
}

std::vector<FlowLine> trace_streamlines(const BatchVelocity& field, const std::vector<Vec3>& seeds,
                                        const std::vector<int>& direction, double step_m, int max_points,
                                        const TraceBox& box, double min_speed_mps, long long* evaluated) {
  const size_t n = seeds.size();
  std::vector<FlowLine> lines(n);
  std::vector<size_t> active;  // lines still being traced
  std::vector<Vec3> x;         // their newest points
  for (size_t k = 0; k < n; ++k)
    if (box.contains(seeds[k])) active.push_back(k);
  x.reserve(active.size());
  for (size_t k : active) x.push_back(seeds[k]);
  long long count = 0;
  auto eval = [&](const std::vector<Vec3>& p) {
    count += static_cast<long long>(p.size());
    return field(p);
  };
  // dx/ds = d V / |V|; a zero or non-finite speed gives no direction (the line ends there).
  auto unit = [&](const Vec3& v, double d, bool& ok) {
    const double s = v.norm();
    ok = std::isfinite(s) && s >= min_speed_mps && s > 0.0;
    return ok ? Vec3(d * v / s) : Vec3(Vec3::Zero());
  };
  std::vector<Vec3> v = eval(x);
  for (int point = 0; !active.empty(); ++point) {
    const size_t m = active.size();
    std::vector<char> ok(m, 1);
    // Record the current points with their speeds.
    for (size_t a = 0; a < m; ++a) {
      const double s = v[a].norm();
      if (!std::isfinite(s) || s < min_speed_mps || s == 0.0) {
        ok[a] = 0;
        continue;
      }
      lines[active[a]].points_gff_m.push_back(x[a]);
      lines[active[a]].speed_mps.push_back(s);
    }
    if (point + 1 >= max_points) break;
    // One classical RK4 step for every line still going.
    std::vector<Vec3> k1(m), k2(m), k3(m), k4(m), p(m);
    auto stage = [&](std::vector<Vec3>& k, const std::vector<Vec3>& vel) {
      for (size_t a = 0; a < m; ++a) {
        bool good = true;
        k[a] = unit(vel[a], direction[active[a]], good);
        if (!good) ok[a] = 0;
      }
    };
    stage(k1, v);
    for (size_t a = 0; a < m; ++a) p[a] = x[a] + 0.5 * step_m * k1[a];
    stage(k2, eval(p));
    for (size_t a = 0; a < m; ++a) p[a] = x[a] + 0.5 * step_m * k2[a];
    stage(k3, eval(p));
    for (size_t a = 0; a < m; ++a) p[a] = x[a] + step_m * k3[a];
    stage(k4, eval(p));
    std::vector<size_t> next_active;
    std::vector<Vec3> next_x;
    for (size_t a = 0; a < m; ++a) {
      if (!ok[a]) continue;
      const Vec3 y = x[a] + (step_m / 6.0) * (k1[a] + 2.0 * k2[a] + 2.0 * k3[a] + k4[a]);
      if (!y.allFinite() || !box.contains(y)) continue;
      next_active.push_back(active[a]);
      next_x.push_back(y);
    }
    active = std::move(next_active);
    x = std::move(next_x);
    if (!active.empty()) v = eval(x);
  }
  for (size_t k = 0; k < n; ++k)
    if (direction[k] < 0) {  // traced against the flow: put its points in the flow's order
      std::reverse(lines[k].points_gff_m.begin(), lines[k].points_gff_m.end());
      std::reverse(lines[k].speed_mps.begin(), lines[k].speed_mps.end());
    }
  if (evaluated != nullptr) *evaluated += count;
  return lines;
}

namespace {

struct Rig {
  std::vector<const StructuredGrid*> sails;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = Vec3::Constant(-std::numeric_limits<double>::max());
};

Rig rig_of(const Configuration& config) {
  Rig r;
  for (const Component& c : config.components()) {
    if (c.kind != ComponentKind::kLiftingSurface || c.grid.ni < 2 || c.grid.nj < 2) continue;
    r.sails.push_back(&c.grid);
    for (const Vec3& p : c.grid.points_gff_m) {
      r.lo = r.lo.cwiseMin(p);
      r.hi = r.hi.cwiseMax(p);
    }
  }
  return r;
}

// The leech (i = ni - 1) of `g` at height z, interpolated between the rows about it; false
// when z is outside the leech's height.
bool leech_at(const StructuredGrid& g, double z, Vec3& out) {
  for (int j = 0; j + 1 < g.nj; ++j) {
    const Vec3 &a = g.at(g.ni - 1, j), &b = g.at(g.ni - 1, j + 1);
    const double lo = std::min(a.z(), b.z()), hi = std::max(a.z(), b.z());
    if (z < lo || z > hi || hi - lo <= 0.0) continue;
    out = a + ((z - a.z()) / (b.z() - a.z())) * (b - a);
    return true;
  }
  return false;
}

Vec3 nearest_point(const StructuredGrid& g, const Vec3& p) {
  Vec3 best = g.points_gff_m.front();
  for (const Vec3& q : g.points_gff_m)
    if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
  return best;
}

// The distance from `c` along the horizontal unit vector `d` to the box's side walls.
double distance_to_wall(const TraceBox& box, const Vec3& c, const Vec3& d) {
  double t = std::numeric_limits<double>::max();
  for (int axis = 0; axis < 2; ++axis) {
    if (std::abs(d[axis]) < 1e-12) continue;
    const double wall = d[axis] > 0.0 ? box.hi[axis] : box.lo[axis];
    t = std::min(t, (wall - c[axis]) / d[axis]);
  }
  return t;
}

// The seeds of the survey's lines, each with the way it is traced and what it is.
struct Seeds {
  std::vector<Vec3> points;
  std::vector<int> direction;
  std::vector<std::string> kind;
  void add(const Vec3& p, int d, const char* k) {
    points.push_back(p);
    direction.push_back(d);
    kind.emplace_back(k);
  }
};

// The box: the rig grown by `margin` on every horizontal side (room for the flow to turn
// before the luffs and to leave the leeches), from the water (the mirror) to above the heads.
TraceBox survey_box(const Rig& rig, double margin, bool mirror) {
  TraceBox box;
  box.lo = rig.lo - Vec3(margin, margin, 0.0);
  box.hi = rig.hi + Vec3(margin, margin, 0.25 * margin);
  box.lo.z() = mirror ? 0.0 : rig.lo.z() - margin;
  return box;
}

// At height z: `n` seeds across the apparent wind through the rig's centre, each moved
// upstream to just inside the box's wall.
void add_upstream_seeds(const UnsteadySolver& solver, const Rig& rig, const TraceBox& box, double margin,
                        double z, int n, Seeds& seeds) {
  Vec3 w = solver.onset_flow().apparent_velocity_gff_mps(z);
  w.z() = 0.0;
  if (w.norm() <= 0.0) return;
  w.normalize();
  const Vec3 across = Vec3::UnitZ().cross(w);
  const Vec3 centre = 0.5 * (rig.lo + rig.hi);
  double half = 0.0;  // the rig's half-width across the wind, and a fifth of the margin
  for (const StructuredGrid* g : rig.sails)
    for (const Vec3& p : g->points_gff_m) half = std::max(half, std::abs((p - centre).dot(across)));
  half += 0.2 * margin;
  const Vec3 c(centre.x(), centre.y(), z);
  for (int k = 0; k < n; ++k) {
    const double s = n == 1 ? 0.0 : -half + 2.0 * half * k / (n - 1);
    const Vec3 abreast = c + s * across;
    if (!box.contains(abreast)) continue;
    seeds.add(abreast - 0.97 * distance_to_wall(box, abreast, -w) * w, +1, "upstream");
  }
}

// At height z, the slots: midway between a forward sail's leech (smaller X: the wind blows
// towards +X) and the nearest point of a sail aft of it, when they are within a chord; each
// traced against the flow, then along it.
void add_slot_seeds(const Rig& rig, double z, double chord, Seeds& seeds) {
  for (const StructuredGrid* a : rig.sails)
    for (const StructuredGrid* b : rig.sails) {
      if (a == b || a->at(0, 0).x() >= b->at(0, 0).x()) continue;
      Vec3 leech;
      if (!leech_at(*a, z, leech)) continue;
      const Vec3 q = nearest_point(*b, leech);
      if ((q - leech).norm() > chord) continue;
      for (const int d : {-1, +1}) seeds.add(0.5 * (leech + q), d, "slot");
    }
}

// The traced lines of `seeds` with their kinds, a slot's two halves joined into one line (the
// half traced against the flow, then the other; their common seed once); lines of fewer than
// two points dropped.
std::vector<FlowLine> joined_lines(std::vector<FlowLine> traced, const Seeds& seeds) {
  std::vector<FlowLine> out;
  for (size_t k = 0; k < traced.size(); ++k) {
    traced[k].seed = seeds.kind[k];
    if (seeds.kind[k] == "slot" && seeds.direction[k] < 0 && k + 1 < traced.size()) {
      FlowLine& up = traced[k];
      FlowLine& down = traced[k + 1];
      if (!down.points_gff_m.empty() && !up.points_gff_m.empty()) {  // the seed is in both
        up.points_gff_m.pop_back();
        up.speed_mps.pop_back();
      }
      up.points_gff_m.insert(up.points_gff_m.end(), down.points_gff_m.begin(), down.points_gff_m.end());
      up.speed_mps.insert(up.speed_mps.end(), down.speed_mps.begin(), down.speed_mps.end());
      if (up.points_gff_m.size() >= 2) out.push_back(std::move(up));
      ++k;
      continue;
    }
    if (traced[k].points_gff_m.size() >= 2) out.push_back(std::move(traced[k]));
  }
  return out;
}

// A horizontal grid of points over the box at `height_m`, `long_side` points along its longer side.
FlowSlice slice_points(const TraceBox& box, double height_m, int long_side) {
  FlowSlice sl;
  sl.height_m = height_m;
  const Vec3 diagonal = box.hi - box.lo;
  const double lx = diagonal.x(), ly = diagonal.y();
  long_side = std::max(2, long_side);
  sl.nx = lx >= ly ? long_side : std::max(2, static_cast<int>(std::lround(long_side * lx / ly)));
  sl.ny = lx >= ly ? std::max(2, static_cast<int>(std::lround(long_side * ly / lx))) : long_side;
  sl.points_gff_m.reserve(static_cast<size_t>(sl.nx * sl.ny));
  for (int j = 0; j < sl.ny; ++j)
    for (int i = 0; i < sl.nx; ++i)
      sl.points_gff_m.emplace_back(box.lo.x() + lx * i / (sl.nx - 1), box.lo.y() + ly * j / (sl.ny - 1),
                                   height_m);
  return sl;
}

// The volume's nodes: a horizontal grid over the box (`long_side` nodes along its longer
// side, as the slice's) at `levels` heights from the box's floor to its roof.
FlowVolume volume_nodes(const TraceBox& box, int long_side, int levels) {
  FlowVolume v;
  if (levels < 2) return v;
  const FlowSlice plan = slice_points(box, box.lo.z(), long_side);
  v.nx = plan.nx;
  v.ny = plan.ny;
  v.nz = levels;
  v.lo = box.lo;
  v.hi = box.hi;
  return v;
}

}  // namespace

Vec3 FlowVolume::node(int i, int j, int k) const {
  const Vec3 d = hi - lo;
  return lo + Vec3(d.x() * i / (nx - 1), d.y() * j / (ny - 1), d.z() * k / (nz - 1));
}

FlowSlice cut_slice(const FlowVolume& v, int normal_axis, double position_m) {
  FlowSlice s;
  if (v.empty() || v.velocity_gff_mps.size() != static_cast<size_t>(v.nx) * v.ny * v.nz) return s;
  const int axis = normal_axis == 0 ? 0 : 2;
  const int layers = axis == 0 ? v.nx : v.nz;
  const double lo = v.lo[axis], hi = v.hi[axis];
  const double p = std::clamp(position_m, lo, hi);
  // The two node layers about p and the weight of the upper one.
  const double t = hi > lo ? (p - lo) / (hi - lo) * (layers - 1) : 0.0;
  const int a = std::clamp(static_cast<int>(std::floor(t)), 0, layers - 2);
  const double w = t - a;
  auto at = [&](int i, int j, int k) {
    return v.velocity_gff_mps[(static_cast<size_t>(k) * v.ny + j) * v.nx + i];
  };
  s.normal_axis = axis;
  s.position_m = p;
  s.height_m = axis == 2 ? p : 0.0;
  s.nx = axis == 0 ? v.ny : v.nx;  // vertical: Y across, Z up; horizontal: X along, Y across
  s.ny = axis == 0 ? v.nz : v.ny;
  s.points_gff_m.reserve(static_cast<size_t>(s.nx) * s.ny);
  s.velocity_gff_mps.reserve(s.points_gff_m.capacity());
  for (int j = 0; j < s.ny; ++j)
    for (int i = 0; i < s.nx; ++i) {
      Vec3 x;
      if (axis == 0) {
        x = v.node(a, i, j);
        x.x() = p;
        s.velocity_gff_mps.push_back((1.0 - w) * at(a, i, j) + w * at(a + 1, i, j));
      } else {
        x = v.node(i, j, a);
        x.z() = p;
        s.velocity_gff_mps.push_back((1.0 - w) * at(i, j, a) + w * at(i, j, a + 1));
      }
      s.points_gff_m.push_back(x);
    }
  return s;
}

FlowSurvey survey_flow(const UnsteadySolver& solver, const FlowSurveySettings& settings, int step) {
  const auto start = std::chrono::steady_clock::now();
  FlowSurvey out;
  out.step = step;
  out.reference_speed_mps = solver.reference_speed_mps();
  const Rig rig = rig_of(solver.configuration());
  if (rig.sails.empty()) return out;
  const double chord = solver.mean_chord_m();
  const double height = rig.hi.z();
  out.rig_top_m = height;
  // A chord, or a quarter of the rig's height if that is more.
  const double margin = std::max(chord, 0.25 * height);
  const TraceBox box = survey_box(rig, margin, solver.options().mirror);
  Seeds seeds;
  for (const double f : {0.25, 0.5, 0.75}) {
    add_upstream_seeds(solver, rig, box, margin, f * height, std::max(1, settings.seeds_per_height), seeds);
    add_slot_seeds(rig, f * height, chord, seeds);
  }
  const BatchVelocity field = [&solver](const std::vector<Vec3>& p) { return solver.velocity_at(p); };
  const double step_m = settings.step_chords * chord;
  // Room for a line that winds: three times the box's diagonal.
  const int max_points = static_cast<int>(std::ceil(3.0 * (box.hi - box.lo).norm() / step_m)) + 1;
  const double min_speed = 1e-6 * std::max(out.reference_speed_mps, 1e-9);
  out.lines = joined_lines(trace_streamlines(field, seeds.points, seeds.direction, step_m, max_points, box,
                                             min_speed, &out.points_evaluated),
                           seeds);
  out.slice = slice_points(box, std::clamp(settings.slice_height_fraction, 0.0, 1.0) * height,
                           settings.slice_points_long);
  out.slice.velocity_gff_mps = solver.velocity_at(out.slice.points_gff_m);
  out.points_evaluated += static_cast<long long>(out.slice.points_gff_m.size());
  out.volume = volume_nodes(box, settings.volume_points_long, settings.volume_levels);
  if (!out.volume.empty()) {
    std::vector<Vec3> nodes;
    nodes.reserve(static_cast<size_t>(out.volume.nx) * out.volume.ny * out.volume.nz);
    for (int k = 0; k < out.volume.nz; ++k)
      for (int j = 0; j < out.volume.ny; ++j)
        for (int i = 0; i < out.volume.nx; ++i) nodes.push_back(out.volume.node(i, j, k));
    out.volume.velocity_gff_mps = solver.velocity_at(nodes);
    out.points_evaluated += static_cast<long long>(nodes.size());
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace telltale::aero
