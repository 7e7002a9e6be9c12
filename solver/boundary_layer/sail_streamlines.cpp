// SPDX-License-Identifier: GPL-3.0-or-later
#include "boundary_layer/sail_streamlines.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include <omp.h>

#include "core/validation.h"

namespace telltale::boundary_layer {
namespace {

using geometry::Face;

struct Ctx {
  const SailSurface& s;
  const SailOptions& o;
  int ni = 0, nj = 0;  // panels
  std::vector<Vec3> vel[2];
  std::size_t at(int i, int j) const { return static_cast<std::size_t>(j * ni + i); }
  const std::vector<Vec3>& face_velocity(Face f) const { return vel[f == Face::kWindward ? 0 : 1]; }
};

void validate_sizes(const SailSurface& s) {
  Validator v;
  v.require(s.grid != nullptr && s.grid->ni >= 3 && s.grid->nj >= 2,
            "surface.grid: violated constraint: a grid of at least 3 x 2 nodes");
  if (!v.ok()) v.throw_if_any();
  const std::size_t n = static_cast<std::size_t>(s.grid->ni - 1) * static_cast<std::size_t>(s.grid->nj - 1);
  const auto same = [&](const char* field, std::size_t got) {
    v.require(got == n, std::string(field) + " has " + std::to_string(got) +
                            " values, violated constraint: one per panel of the grid (" + std::to_string(n) +
                            ")");
  };
  same("panel_centre_gff_m", s.panel_centre_gff_m.size());
  same("normal_gff", s.normal_gff.size());
  same("panel_area_m2", s.panel_area_m2.size());
  same("windward_velocity_gff_mps", s.windward_velocity_gff_mps.size());
  same("leeward_velocity_gff_mps", s.leeward_velocity_gff_mps.size());
  v.in_range("air_density_kgm3", s.air_density_kgm3, 1e-3, 1e4, " kg/m^3");
  v.throw_if_any();
}

// Chordwise unit direction at panel i of row j (between neighbouring panel centres).
Vec3 chordwise(const Ctx& c, int i, int j) {
  const int a = std::max(0, i - 1), b = std::min(c.ni - 1, i + 1);
  const Vec3 d = c.s.panel_centre_gff_m[c.at(b, j)] - c.s.panel_centre_gff_m[c.at(a, j)];
  return d.norm() > 0.0 ? Vec3(d.normalized()) : Vec3(Vec3::UnitX());
}

double chordwise_speed(const Ctx& c, Face f, int i, int j) {
  return c.face_velocity(f)[c.at(i, j)].dot(chordwise(c, i, j));
}

double tangential_speed(const Ctx& c, Face f, int i, int j) {
  const Vec3& V = c.face_velocity(f)[c.at(i, j)];
  const Vec3& n = c.s.normal_gff[c.at(i, j)];
  return (V - V.dot(n) * n).norm();
}

// The attachment line of row j: the face on which the chordwise flow near the luff points
// forward, and the u where it turns aft (linear between panel centres). nullopt: at the luff.
struct Attachment {
  Face face;
  double u;
  int first_aft_panel;
};
std::optional<Attachment> find_attachment(const Ctx& c, int j) {
  const double w0 = chordwise_speed(c, Face::kWindward, 0, j);
  const double l0 = chordwise_speed(c, Face::kLeeward, 0, j);
  if (w0 >= 0.0 && l0 >= 0.0) return std::nullopt;
  const Face f = w0 < l0 ? Face::kWindward : Face::kLeeward;
  double prev = std::min(w0, l0);
  for (int i = 1; i < c.ni; ++i) {
    const double now = chordwise_speed(c, f, i, j);
    if (now > 0.0) {
      const double t = prev / (prev - now);  // zero crossing between centres i-1 and i
      return Attachment{f, (i - 0.5 + t) / c.ni, i};
    }
    prev = now;
  }
  return std::nullopt;  // the whole face flows forward: no attachment line found; start at the luff
}

// Appends a station if it lies ahead of the last one (the march needs increasing s).
void push(std::vector<LinePoint>& pts, std::vector<double>& ue, LinePoint p, double speed) {
  if (!pts.empty()) {
    const double ds = (p.point_gff_m - pts.back().point_gff_m).norm();
    if (ds < 1e-9) return;
    p.s_m = pts.back().s_m + ds;
  } else {
    p.s_m = 0.0;
  }
  pts.push_back(p);
  ue.push_back(speed);
}

void append_trace(const geometry::FlowLine& fl, Face f, std::vector<LinePoint>& pts,
                  std::vector<double>& ue) {
  for (std::size_t k = 0; k < fl.u.size(); ++k)
    push(pts, ue, LinePoint{f, fl.u[k], fl.v[k], fl.points_gff_m[k], 0.0}, fl.speed_mps[k]);
}

std::optional<LinePoint> point_at_s(const std::vector<LinePoint>& pts, double s) {
  for (std::size_t k = 1; k < pts.size(); ++k) {
    if (pts[k].s_m < s) continue;
    const LinePoint& a = pts[k - 1];
    const LinePoint& b = pts[k];
    const double t = b.s_m > a.s_m ? (s - a.s_m) / (b.s_m - a.s_m) : 0.0;
    LinePoint p = t < 0.5 ? a : b;  // face of the nearer station
    p.u = a.u + t * (b.u - a.u);
    p.v = a.v + t * (b.v - a.v);
    p.point_gff_m = a.point_gff_m + t * (b.point_gff_m - a.point_gff_m);
    p.s_m = s;
    return p;
  }
  return std::nullopt;
}

// The seed of the one trace a line needs (line_of): on its face, from the attachment line
// where that face carries it, else from the luff.
geometry::FlowSeed trace_seed(Face f, double v, const std::optional<Attachment>& att) {
  const double u = att && att->face == f ? att->u : 0.0;
  return {std::clamp(u, 0.0, 1.0), std::clamp(v, 0.0, 1.0)};
}

// The traces of several seeds on face f, in one call (one interpolation field of the face
// for all of them; each seed's trace is independent of the others). One station per grid
// cell along the line: the edge velocity is known once per panel, so finer stations add
// cost (the march's is per station) and no information; the march sub-steps each interval
// itself (Options::max_substep_theta) for its accuracy.
std::vector<geometry::FlowLine> trace_face(const Ctx& c, Face f,
                                           const std::vector<geometry::FlowSeed>& seeds) {
  geometry::TraceOptions o;
  o.step_cells = 1.0;
  return geometry::trace_surface_flow(*c.s.grid, GridParameters{}, f, c.face_velocity(f), seeds, o);
}

// The current tangential face speed of the panel of every point of a line.
std::vector<double> speeds_along(const Ctx& c, const SailLine& l) {
  std::vector<double> out(l.points.size());
  for (std::size_t k = 0; k < l.points.size(); ++k) {
    const LinePoint& p = l.points[k];
    const int i = std::clamp(static_cast<int>(p.u * c.ni), 0, c.ni - 1);
    const int j = std::clamp(static_cast<int>(p.v * c.nj), 0, c.nj - 1);
    out[k] = tangential_speed(c, p.face, i, j);
  }
  return out;
}

// The layer of face f for the seed at height v in row j; fl: its trace (trace_seed).
SailLine line_of(const Ctx& c, Face f, int j, double v, const std::optional<Attachment>& att,
                 const geometry::FlowLine& fl) {
  SailLine line;
  line.face = f;
  line.row = j;
  line.seed_v = v;
  std::vector<double> ue;
  if (!att) {  // sharp luff: both faces start there with the first speed
    append_trace(fl, f, line.points, ue);
    line.stop = fl.stop;
  } else if (att->face == f) {  // this face carries the attachment line: a stagnation start
    line.stagnation_start = true;
    append_trace(fl, f, line.points, ue);
    line.stop = fl.stop;
  } else {  // from the attachment line forward along the other face, round the luff, then aft
    line.stagnation_start = true;
    const Face a = att->face;
    const StructuredGrid& g = *c.s.grid;
    const GridParameters none;
    push(line.points, ue, LinePoint{a, att->u, v, geometry::surface_point(g, none, att->u, v), 0.0}, 0.0);
    for (int i = att->first_aft_panel - 1; i >= 0; --i) {
      const double u = (i + 0.5) / c.ni;
      push(line.points, ue, LinePoint{a, u, v, geometry::surface_point(g, none, u, v), 0.0},
           tangential_speed(c, a, i, j));
    }
    append_trace(fl, f, line.points, ue);
    line.stop = fl.stop;
  }
  if (line.points.size() < 2) {  // flow leaving at once: a line of the row's panel centres
    line.points.clear();
    ue.clear();
    const GridParameters none;
    for (int i = 0; i < c.ni; ++i) {
      const double u = (i + 0.5) / c.ni;
      push(line.points, ue, LinePoint{f, u, v, geometry::surface_point(*c.s.grid, none, u, v), 0.0},
           tangential_speed(c, f, i, j));
    }
  }
  // The march divides by ue: stagnant stations past the start are floored (as on a sail
  // they are only met at an attachment line).
  const double umax = *std::max_element(ue.begin(), ue.end());
  for (std::size_t k = 0; k < ue.size(); ++k)
    ue[k] = k == 0 && line.stagnation_start ? 0.0 : std::max(ue[k], 1e-3 * umax + 1e-9);
  Options mo = c.o.march;
  const auto& trip = f == Face::kWindward ? c.o.forced_transition_windward : c.o.forced_transition_leeward;
  if (trip) mo.forced_transition_s_m = *trip * line.points.back().s_m;
  std::vector<double> s;
  for (const LinePoint& p : line.points) s.push_back(p.s_m);
  line.layer = march(s, ue, mo);
  if (line.layer.transition_s_m) line.transition = point_at_s(line.points, *line.layer.transition_s_m);
  std::optional<double> sep = line.layer.turbulent_separation_s_m;
  if (line.layer.bubble_burst && line.layer.laminar_separation_s_m &&
      (!sep || *line.layer.laminar_separation_s_m < *sep))
    sep = line.layer.laminar_separation_s_m;
  if (sep) line.separation = point_at_s(line.points, *sep);
  line.marched_speed_mps = speeds_along(c, line);
  return line;
}

// A line kept from the last update: every point's panel speed within tol of the line's
// largest speed of its baseline.
bool still_valid(const Ctx& c, const SailLine& l, double tol) {
  if (l.marched_speed_mps.size() != l.points.size() || l.points.empty()) return false;
  const std::vector<double> now = speeds_along(c, l);
  const double ref = *std::max_element(l.marched_speed_mps.begin(), l.marched_speed_mps.end());
  for (std::size_t k = 0; k < now.size(); ++k)
    if (!(std::abs(now[k] - l.marched_speed_mps[k]) <= tol * ref)) return false;
  return true;
}

void resize(FacePanels& f, std::size_t n) {
  f.cf.assign(n, 0.0);
  f.tau_Pa.assign(n, 0.0);
  f.delta_star_m.assign(n, 0.0);
  f.theta_m.assign(n, 0.0);
  f.h.assign(n, 0.0);
  f.blowing_mps.assign(n, 0.0);
  f.held_speed_mps.assign(n, 0.0);
  f.outflow_mps.assign(n, 0.0);
  f.state.assign(n, FlowState::kLaminar);
  f.crossed.assign(n, 0);
}

// Per interval of every line: the layer's mean over the interval (cf, delta*, theta, H)
// and its wall-shear integral, into the panel of the interval's midpoint on that face,
// arc-length weighted. The shear integral is the momentum integral the march satisfies,
// int tau ds / rho = [ue^2 theta] + int delta* ue due: exact at a sharp edge (theta = 0)
// where tau ~ s^-1/2 would make a quadrature of the station cf miss the first panel.
void bin_stations(const Ctx& c, const std::vector<SailLine>& lines, SailBoundaryLayer& out) {
  const std::size_t n = static_cast<std::size_t>(c.ni * c.nj);
  std::vector<double> weight[2] = {std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  FacePanels* faces[2] = {&out.windward, &out.leeward};
  const double rho = c.s.air_density_kgm3;
  for (const SailLine& l : lines) {
    const auto& st = l.layer.stations;
    for (std::size_t k = 1; k < st.size() && k < l.points.size(); ++k) {
      const Station& a = st[k - 1];
      const Station& b = st[k];
      const double ds = b.s_m - a.s_m;
      if (ds <= 0.0) continue;
      const LinePoint& p = l.points[k];
      const double um = 0.5 * (l.points[k - 1].u + p.u), vm = 0.5 * (l.points[k - 1].v + p.v);
      const int i = std::clamp(static_cast<int>(um * c.ni), 0, c.ni - 1);
      const int j = std::clamp(static_cast<int>(vm * c.nj), 0, c.nj - 1);
      const int fi = p.face == Face::kWindward ? 0 : 1;
      FacePanels& f = *faces[fi];
      const std::size_t q = c.at(i, j);
      const double ua2 = a.ue_bl_mps * a.ue_bl_mps, ub2 = b.ue_bl_mps * b.ue_bl_mps;
      const double shear =
          rho * (ub2 * b.theta_m - ua2 * a.theta_m + 0.25 * (a.delta_star_m + b.delta_star_m) * (ub2 - ua2));
      weight[fi][q] += ds;
      f.tau_Pa[q] += shear;
      f.cf[q] += ds * 0.5 * (a.cf + b.cf);
      f.delta_star_m[q] += ds * 0.5 * (a.delta_star_m + b.delta_star_m);
      f.theta_m[q] += ds * 0.5 * (a.theta_m + b.theta_m);
      f.h[q] += ds * 0.5 * (a.h + b.h);
      f.blowing_mps[q] +=
          b.ue_bl_mps * b.delta_star_m - a.ue_bl_mps * a.delta_star_m;  // ds x d(ue delta*)/ds
      f.state[q] = b.state;
      f.crossed[q] = 1;
    }
  }
  for (int fi = 0; fi < 2; ++fi) {
    FacePanels& f = *faces[fi];
    for (std::size_t q = 0; q < n; ++q) {
      if (weight[fi][q] <= 0.0) continue;
      for (std::vector<double>* v : {&f.cf, &f.tau_Pa, &f.delta_star_m, &f.theta_m, &f.h, &f.blowing_mps})
        (*v)[q] /= weight[fi][q];
    }
    // Panels no line crossed: the nearest crossed panel of the column, then of the row.
    const std::vector<char> crossed = f.crossed;
    for (int j = 0; j < c.nj; ++j)
      for (int i = 0; i < c.ni; ++i) {
        const std::size_t q = c.at(i, j);
        if (crossed[q]) continue;
        std::optional<std::size_t> src;
        for (int d = 1; d < std::max(c.ni, c.nj) && !src; ++d)
          for (const auto& [ii, jj] :
               {std::pair{i, j - d}, std::pair{i, j + d}, std::pair{i - d, j}, std::pair{i + d, j}})
            if (!src && ii >= 0 && ii < c.ni && jj >= 0 && jj < c.nj && crossed[c.at(ii, jj)])
              src = c.at(ii, jj);
        if (!src) continue;
        for (std::vector<double>* v : {&f.cf, &f.tau_Pa, &f.delta_star_m, &f.theta_m, &f.h, &f.blowing_mps})
          (*v)[q] = (*v)[*src];
        f.state[q] = f.state[*src];
      }
  }
}

// Wall shear of every panel of both faces along that face's tangential flow, summed.
void integrate_friction(const Ctx& c, SailBoundaryLayer& out) {
  const std::size_t n = static_cast<std::size_t>(c.ni * c.nj);
  out.panel_friction_gff_N.assign(n, Vec3::Zero());
  for (int fi = 0; fi < 2; ++fi) {
    const Face face = fi == 0 ? Face::kWindward : Face::kLeeward;
    FacePanels& f = fi == 0 ? out.windward : out.leeward;
    for (std::size_t q = 0; q < n; ++q) {
      const Vec3& V = c.face_velocity(face)[q];
      const Vec3& nrm = c.s.normal_gff[q];
      const Vec3 t = V - V.dot(nrm) * nrm;
      if (f.state[q] == FlowState::kSeparated) f.separated_area_m2 += c.s.panel_area_m2[q];
      if (t.norm() <= 0.0) continue;
      out.panel_friction_gff_N[q] += f.tau_Pa[q] * c.s.panel_area_m2[q] * t.normalized();
    }
  }
  for (std::size_t q = 0; q < n; ++q) {
    out.friction_force_gff_N += out.panel_friction_gff_N[q];
    out.friction_moment_gff_Nm += c.s.panel_centre_gff_m[q].cross(out.panel_friction_gff_N[q]);
  }
}

}  // namespace

SailBoundaryLayer sail_boundary_layer(const SailSurface& surface, const SailOptions& options, int threads,
                                      const SailBoundaryLayer* previous) {
  validate_sizes(surface);
  options.validate().throw_if_any();
  Ctx c{surface, options, 0, 0, {}};
  c.ni = surface.grid->ni - 1;
  c.nj = surface.grid->nj - 1;
  c.vel[0].assign(surface.windward_velocity_gff_mps.begin(), surface.windward_velocity_gff_mps.end());
  c.vel[1].assign(surface.leeward_velocity_gff_mps.begin(), surface.leeward_velocity_gff_mps.end());
  SailBoundaryLayer out;
  out.panels_i = c.ni;
  out.panels_j = c.nj;
  const int per_row = options.streamlines_per_row;
  std::vector<std::optional<Attachment>> att(static_cast<std::size_t>(c.nj));
  for (int j = 0; j < c.nj; ++j) att[static_cast<std::size_t>(j)] = find_attachment(c, j);
  // The lines are independent: traced and marched in parallel, each into its own slot (the
  // order, and so the result, does not depend on the thread count).
  const int n_lines = c.nj * per_row * 2;
  out.lines.resize(static_cast<std::size_t>(n_lines));
  const bool reuse = previous && options.remarch_tolerance > 0.0 &&
                     previous->lines.size() == out.lines.size() && previous->panels_i == c.ni &&
                     previous->panels_j == c.nj;
  std::vector<char> kept(static_cast<std::size_t>(n_lines), 0);
  std::vector<std::exception_ptr> failed(static_cast<std::size_t>(n_lines));
  const int nt = threads > 0 ? threads : omp_get_max_threads();
  const auto row_of = [&](int q) { return q / (2 * per_row); };
  const auto face_of = [](int q) { return q % 2 == 0 ? Face::kWindward : Face::kLeeward; };
  const auto height_of = [&](int q) { return (row_of(q) + ((q / 2) % per_row + 0.5) / per_row) / c.nj; };
  for (int q = 0; q < n_lines; ++q) {
    const auto slot = static_cast<std::size_t>(q);
    kept[slot] = reuse && still_valid(c, previous->lines[slot], options.remarch_tolerance);
  }
  // The traces of the lines to march, per face in as many batches as threads.
  std::vector<geometry::FlowLine> traces(static_cast<std::size_t>(n_lines));
  std::vector<int> todo[2];
  for (int q = 0; q < n_lines; ++q)
    if (!kept[static_cast<std::size_t>(q)]) todo[q % 2].push_back(q);
  const int batches = std::max(nt, 1);
#pragma omp parallel for schedule(dynamic, 1) num_threads(nt) if (nt > 1)
  for (int t = 0; t < 2 * batches; ++t) {
    const std::vector<int>& lines = todo[t % 2];
    const std::size_t b = static_cast<std::size_t>(t / 2), nb = static_cast<std::size_t>(batches);
    const std::size_t from = lines.size() * b / nb, to = lines.size() * (b + 1) / nb;
    if (from == to) continue;
    try {
      std::vector<geometry::FlowSeed> seeds;
      for (std::size_t k = from; k < to; ++k)
        seeds.push_back(trace_seed(face_of(lines[k]), height_of(lines[k]),
                                   att[static_cast<std::size_t>(row_of(lines[k]))]));
      std::vector<geometry::FlowLine> fl = trace_face(c, face_of(lines[from]), seeds);
      for (std::size_t k = from; k < to; ++k)
        traces[static_cast<std::size_t>(lines[k])] = std::move(fl[k - from]);
    } catch (...) {
      failed[static_cast<std::size_t>(lines[from])] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
#pragma omp parallel for schedule(dynamic, 1) num_threads(nt) if (nt > 1)
  for (int q = 0; q < n_lines; ++q) {
    const auto slot = static_cast<std::size_t>(q);
    try {
      if (kept[slot]) {
        out.lines[slot] = previous->lines[slot];
        continue;
      }
      const int j = row_of(q);
      out.lines[slot] =
          line_of(c, face_of(q), j, height_of(q), att[static_cast<std::size_t>(j)], traces[slot]);
    } catch (...) {
      failed[slot] = std::current_exception();
    }
  }
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
  for (char k : kept) out.kept_lines += k;
  for (const SailLine& l : out.lines)
    if (l.layer.termination == Termination::kDegraded) ++out.degraded_lines;
  resize(out.windward, static_cast<std::size_t>(c.ni * c.nj));
  resize(out.leeward, static_cast<std::size_t>(c.ni * c.nj));
  bin_stations(c, out.lines, out);
  integrate_friction(c, out);
  return out;
}

}  // namespace telltale::boundary_layer
