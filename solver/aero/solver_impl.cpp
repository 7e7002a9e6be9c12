// SPDX-License-Identifier: GPL-3.0-or-later
// One time step (docs/theory.md §3): assemble (if the geometry changed), solve with the wake
// of the previous steps, evaluate surface velocities and forces, shed and convect.
#include "aero/detail/solver_impl.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "aero/detail/induced_velocity.h"
#include "aero/detail/trefftz.h"
#include "core/run.h"
#include "core/validation.h"
#include "geometry/centre_of_effort.h"

namespace telltale::aero {

SolverImpl::SolverImpl(Configuration in, std::shared_ptr<const wind::OnsetFlow> flow, Options o)
    : opt(std::move(o)), config(std::move(in)), onset(std::move(flow)) {
  opt.validate().throw_if_any();
  Validator v;
  v.require(config.lifting_surface_count() > 0,
            "aero.components: count = 0, violated constraint: at least one lifting surface");
  v.require(onset != nullptr, "aero.onset: null, violated constraint: an onset flow");
  // The steady step solves the sails' system alone (aero/steady.cpp): a body's doublets
  // and loads would be left out silently.
  v.require(opt.mode != AeroMode::kSteady || config.body_count() == 0,
            "aero.mode = steady with " + std::to_string(config.body_count()) +
                " bodies (mast, hull), violated constraint: time_stepping when there are bodies (the "
                "steady mode does not solve them)");
  v.throw_if_any();
  for (const Component& c : config.components()) {
    if (c.kind != ComponentKind::kLiftingSurface) continue;  // bodies: BodyCoupling below
    surfaces.push_back(build_lattice(c.grid, opt, config.field(c.id)));
    transpiration_mps.emplace_back(size_t(surfaces.back().panels_i * surfaces.back().panels_j), 0.0);
    source_zeta_mps.push_back(transpiration_mps.back());
  }
  layout = make_layout(surfaces);
  gamma = Eigen::VectorXd::Zero(layout.unknowns);
  gamma_prev = gamma;
  guard.build(surfaces, opt.mirror, opt.wake_standoff_fraction);
  resolve_references();
  if (config.body_count() > 0) {
    bodies = std::make_unique<BodyCoupling>(config, opt);
    bodies->set_onset(*onset);
  }
  for (const SurfaceLattice& L : surfaces) {
    wakes.push_back(start_wake(L, near_wake_row(L)));
    wakes.back().core_growth_m_per_row = opt.wake_core_growth_per_chord * V_R_mps * dt_s;
  }
}

std::vector<Vec3> SolverImpl::near_wake_row(const SurfaceLattice& L) const {
  // Prescribed first wake row: one step of the onset flow from the shed line (kept out
  // of the other surfaces), fixed while geometry, onset flow and dt are, so the matrix is.
  std::vector<Vec3> row(L.shed_line.size());
  for (size_t j = 0; j < row.size(); ++j) {
    row[j] = L.shed_line[j] + dt_s * onset->apparent_velocity_gff_mps(L.shed_line[j].z());
    guard.keep_outside(L.shed_line[j], row[j]);
  }
  return row;
}

void SolverImpl::resolve_references() {
  double area = 0.0, zA = 0.0, span = 0.0, planform = 0.0;
  std::vector<double> areas;
  std::vector<Vec3> centres;
  for (const SurfaceLattice& L : surfaces) {
    for (size_t p = 0; p < L.panel_area_m2.size(); ++p) {
      area += L.panel_area_m2[p];
      zA += L.panel_area_m2[p] * L.panel_centre[p].z();
    }
    areas.insert(areas.end(), L.panel_area_m2.begin(), L.panel_area_m2.end());
    centres.insert(centres.end(), L.panel_centre.begin(), L.panel_centre.end());
    const int ni = L.panels_i + 1;
    for (int j = 0; j < L.panels_j; ++j)  // luff length
      span += (L.grid_vertex[size_t((j + 1) * ni)] - L.grid_vertex[size_t(j * ni)]).norm();
    planform += planform_area_m2(L);
  }
  S_R_m2 = opt.reference_area_m2.value_or(opt.reference_area == ReferenceArea::kPlanform ? planform : area);
  z_ref_m = opt.reference_height_m.value_or(zA / area);
  y_ref_m = geometry::centre_of_effort_plane_y_m(areas, centres);
  V_R_mps = opt.reference_speed_mps.value_or(onset->apparent_speed_mps(z_ref_m));
  mean_chord_m = area / span;
  Validator v;
  v.positive("aero reference speed |V_A(z_ref = " + std::to_string(z_ref_m) + " m)|", V_R_mps, " m/s");
  v.throw_if_any();
  dt_s = opt.time_step_s.value_or(opt.wake_row_chords * mean_chord_m / V_R_mps);
  wake_rows_limit =
      wake_rows_for_tolerance(opt, mean_chord_m, (opt.mirror ? 2.0 : 1.0) * span, V_R_mps * dt_s);
  wake_merge_rows =
      opt.wake_merge_after_chords > 0.0
          ? std::max(1, int(std::ceil(opt.wake_merge_after_chords * mean_chord_m / (V_R_mps * dt_s))))
          : 0;
}

LoadContext SolverImpl::load_context() const {
  LoadContext c;
  c.rho_kgm3 = opt.air_density_kgm3;
  c.dt_s = dt_s;
  c.V_R_mps = V_R_mps;
  c.S_R_m2 = S_R_m2;
  Vec3 u = onset->apparent_velocity_gff_mps(z_ref_m);
  u.z() = 0.0;
  c.wind_dir_gff = u.norm() > 0.0 ? Vec3(u.normalized()) : Vec3(Vec3::UnitX());
  c.y_ref_m = y_ref_m;
  c.onset = onset.get();
  return c;
}

std::vector<Vec3> SolverImpl::onset_at(const std::vector<Vec3>& points) const {
  std::vector<Vec3> v(points.size());
  for (size_t k = 0; k < points.size(); ++k) v[k] = onset->apparent_velocity_gff_mps(points[k].z());
  return v;
}

Eigen::VectorXd SolverImpl::right_hand_side(const SegmentSet& W, std::vector<Vec3>& v_colloc) const {
  std::vector<Vec3> colloc;
  for (const SurfaceLattice& L : surfaces)
    colloc.insert(colloc.end(), L.collocation.begin(), L.collocation.end());
  v_colloc = onset_at(colloc);
  add_induced_velocity(W, opt, colloc, v_colloc, &step_evaluations);  // the wake-on-panel terms
  add_source_velocity(surfaces, source_zeta_mps, opt, colloc, v_colloc);
  if (bodies) bodies->add_velocity(colloc, v_colloc, true, false);  // the bodies' known sources
  // Neumann: (V_onset + V_wake + V_sources + A gamma) . n = V_N (paper eq. 1, V_N given).
  Eigen::VectorXd b(layout.unknowns);
  for (const auto& blk : layout.blocks) {
    const SurfaceLattice& L = surfaces[size_t(blk.component)];
    for (int p = 0; p < blk.size; ++p)
      b(blk.offset + p) = transpiration_mps[size_t(blk.component)][size_t(p)] -
                          L.normal[size_t(p)].dot(v_colloc[size_t(blk.offset + p)]);
  }
  return b;
}

void SolverImpl::evaluate_loads(const SegmentSet& B, const InducedVelocity& W, std::vector<Vec3>& v_colloc,
                                StepResult& r) const {
  std::vector<Vec3> colloc, mids;
  std::vector<size_t> mid_first;
  for (const SurfaceLattice& L : surfaces) {
    colloc.insert(colloc.end(), L.collocation.begin(), L.collocation.end());
    mid_first.push_back(mids.size());
    const auto m = segment_midpoints(L);
    mids.insert(mids.end(), m.begin(), m.end());
  }
  add_induced_velocity(B, opt.core_model, colloc, v_colloc, opt.threads);  // V_m: all singularities
  add_induced_velocity(near_wake_segments(), opt.core_model, colloc, v_colloc, opt.threads);
  std::vector<Vec3> v_mid = onset_at(mids);
  add_induced_velocity(B, opt.core_model, mids, v_mid, opt.threads);
  W.add(mids, v_mid);
  add_source_velocity(surfaces, source_zeta_mps, opt, mids, v_mid);
  if (bodies) {  // (their sources are in v_colloc since right_hand_side)
    bodies->add_velocity(colloc, v_colloc, false, true);
    bodies->add_velocity(mids, v_mid, true, true);
  }
  const LoadContext ctx = load_context();
  Vec3 F = Vec3::Zero(), M = Vec3::Zero();
  for (size_t s = 0; s < surfaces.size(); ++s) {
    const auto& blk = layout.blocks[s];
    const SurfaceLattice& L = surfaces[s];
    const std::vector<Vec3> vc(v_colloc.begin() + blk.offset, v_colloc.begin() + blk.offset + blk.size);
    const std::vector<Vec3> vm(v_mid.begin() + long(mid_first[s]),
                               v_mid.begin() + long(mid_first[s]) + L.rings.segment_count());
    SurfaceSnapshot snap;
    snap.component = config.components()[s].id;
    fill_surface_snapshot(L, gamma.data() + blk.offset, gamma_prev.data() + blk.offset, vc, vm, ctx, snap);
    const Vec3 f = snap.loads.force_gff_N, m = snap.loads.moment_gff_Nm;
    snap.loads = make_loads(f, m, ctx);
    F += f;
    M += m;
    r.surfaces.push_back(std::move(snap));
  }
  r.total = make_loads(F, M, ctx);
  std::vector<std::vector<double>> te;
  for (const Wake& w : wakes) te.push_back(w.strength[0]);
  const TrefftzLoads tz =
      trefftz_loads(surfaces, te, ctx.wind_dir_gff, ctx.V_R_mps, ctx.rho_kgm3, opt.mirror);
  const double qS = ctx.q_Pa() * ctx.S_R_m2;
  for (size_t s = 0; s < surfaces.size(); ++s) {
    Loads& l = r.surfaces[s].loads;
    l.induced_drag_trefftz_N = tz.induced_drag_N[s];
    l.lift_trefftz_N = tz.lift_N[s];
    l.CDi_trefftz = l.induced_drag_trefftz_N / qS;
    l.CL_trefftz = l.lift_trefftz_N / qS;
    r.total.induced_drag_trefftz_N += l.induced_drag_trefftz_N;
    r.total.lift_trefftz_N += l.lift_trefftz_N;
  }
  r.total.CDi_trefftz = r.total.induced_drag_trefftz_N / qS;
  r.total.CL_trefftz = r.total.lift_trefftz_N / qS;
  if (!F.allFinite() || !M.allFinite())
    throw DivergenceError(steps, DivergedQuantity::kForce,
                          "aero: non-finite force at step " + std::to_string(steps));
}

std::vector<Vec3> SolverImpl::wake_points(std::vector<size_t>& first) const {
  std::vector<Vec3> pts;
  first.clear();
  for (const Wake& w : wakes) {
    first.push_back(pts.size());
    const auto p = w.flat_points();
    pts.insert(pts.end(), p.begin(), p.end());
  }
  return pts;
}

double SolverImpl::advance_wakes(const InducedVelocity& W) {
  std::vector<size_t> first;
  const std::vector<Vec3> pts = wake_points(first);
  std::vector<Vec3> v = steps <= opt.freeze_wake_after_steps ? off_body_velocity(W, pts)  // force-free
                                                             : onset_at(pts);
  double vmax = 0.0;
  for (const Vec3& u : v) vmax = std::max(vmax, std::isfinite(u.norm()) ? u.norm() : HUGE_VAL);
  if (!(vmax <= opt.divergence_speed_ratio * V_R_mps))
    throw DivergenceError(steps, DivergedQuantity::kWakeSpeed,
                          "aero: wake convection speed " + std::to_string(vmax) + " m/s exceeds " +
                              std::to_string(opt.divergence_speed_ratio) + " x V_R at step " +
                              std::to_string(steps) + "; " + likely_cause());
  for (size_t s = 0; s < wakes.size(); ++s) {
    const SurfaceLattice& L = surfaces[s];
    const size_t end = s + 1 < wakes.size() ? first[s + 1] : pts.size();
    const std::vector<Vec3> vs(v.begin() + long(first[s]), v.begin() + long(end));
    advance_wake(wakes[s], vs, dt_s, near_wake_row(L), wake_rows_limit, guard, wake_merge_rows);
  }
  if (bodies) bodies->keep_outside(wakes, opt.wake_standoff_fraction);
  return vmax;
}

std::vector<Vec3> SolverImpl::off_body_velocity(const InducedVelocity& W,
                                                const std::vector<Vec3>& pts) const {
  std::vector<Vec3> v = onset_at(pts);
  const SegmentSet B = bound_segments(layout, surfaces, gamma, opt, opt.convection_core_fraction);
  add_induced_velocity(B, opt, pts, v, &step_evaluations);  // (aero/detail/induced_velocity.h)
  W.add(pts, v);
  add_source_velocity(surfaces, source_zeta_mps, opt, pts, v);
  if (bodies) bodies->add_velocity(pts, v, true, true);
  return v;
}

std::vector<Vec3> SolverImpl::velocity_at(const std::vector<Vec3>& pts) const {
  std::vector<Vec3> v = onset_at(pts);
  const SegmentSet B = bound_segments(layout, surfaces, gamma, opt, opt.convection_core_fraction);
  add_induced_velocity(B, opt, pts, v);
  const SegmentSet W = wake_segments(wakes, opt, 0);
  add_induced_velocity(W, opt, pts, v);
  add_source_velocity(surfaces, source_zeta_mps, opt, pts, v);
  if (bodies) bodies->add_velocity(pts, v, true, true);
  return v;
}

SegmentSet SolverImpl::near_wake_segments() const {
  SegmentSet S;
  for (const Wake& w : wakes) {  // the matrix rows (ring row 0 in time stepping)
    const int mr = w.matrix_rows;
    const RingGrid g = w.ring_grid(0, mr);
    std::vector<double> ring(size_t(g.ring_count()));
    for (int j = 0; j < g.nvj - 1; ++j)
      for (int k = 0; k < mr; ++k) ring[size_t(j * mr + k)] = w.strength[size_t(k)][size_t(j)];
    append_segments(g, g.segment_strengths(ring), w.segment_cores(g, 0), opt.core_model, S);
  }
  if (opt.mirror) S.append_mirror_images(S.size());
  return S;
}

void SolverImpl::record_evaluations(StepResult& r) {
  r.wake_evaluator = step_evaluations;
  evaluator_totals.add(step_evaluations);
}

void SolverImpl::fill_wake_snapshots(StepResult& r) const {
  for (size_t s = 0; s < wakes.size(); ++s) {
    const Wake& w = wakes[s];
    WakeSnapshot ws;
    ws.component = config.components()[s].id;
    ws.edge = ShedEdge::kTrailingEdge;
    ws.rows = static_cast<int>(w.rows.size());
    ws.points_per_row = w.points_per_row;
    ws.points_gff_m = w.flat_points();
    for (const auto& row : w.strength)
      ws.ring_strength_m2ps.insert(ws.ring_strength_m2ps.end(), row.begin(), row.end());
    r.wakes.push_back(std::move(ws));
  }
}

Eigen::VectorXd SolverImpl::solve_matrix_free(const Eigen::VectorXd& b, SolveInfo& info) const {
  Eigen::VectorXd g = matrix_free->solve(b, gamma, info);
  const double tol = std::max(opt.gmres_tolerance, kMatrixFreeResidualFloor);
  if (!(info.relative_residual <= 10.0 * tol)) {
    std::ostringstream os;
    os << "aero: the matrix-free GMRES (aero.matrix_free_above_unknowns = " << opt.matrix_free_above_unknowns
       << " < " << layout.unknowns << " unknowns) stalled at a relative residual of "
       << info.relative_residual << " after " << info.iterations
       << " products, violated constraint: residual <= " << 10.0 * tol;
    throw DivergenceError(steps + 1, DivergedQuantity::kRingStrength, os.str());
  }
  return g;
}

StepResult SolverImpl::step() {
  if (opt.mode == AeroMode::kSteady) return steady_step();
  step_evaluations = {};
  StepResult r;
  if (matrix_dirty) {
    matrix_free.reset();
    if (uses_matrix_free(opt, layout.unknowns, bodies != nullptr)) {
      matrix_free = std::make_unique<MatrixFreeSystem>(layout, surfaces, wakes, opt);
      linear = LinearSolver{};  // no dense matrix kept beside it
    }
  }
  if (matrix_dirty && !matrix_free) {
    Eigen::MatrixXd A = assemble_matrix(layout, surfaces, wakes, opt);
    if (bodies)
      bodies->set_matrix(std::move(A), layout, surfaces, wakes);
    else
      linear.set_matrix(std::move(A));
  }
  matrix_dirty = false;
  std::vector<Vec3> v_colloc;
  const Eigen::VectorXd b = right_hand_side(wake_segments(wakes, opt, 1), v_colloc);  // the known wake
  SolveInfo info;
  const Eigen::VectorXd g = bodies        ? bodies->solve(b, wakes, gamma, steps + 1, info)
                            : matrix_free ? solve_matrix_free(b, info)
                                          : linear.solve(b, gamma, opt, info);
  check_ring_strengths(g);
  gamma_prev = gamma;
  gamma = g;
  for (size_t s = 0; s < surfaces.size(); ++s) {  // implicit Kutta: the near-wake ring = TE ring
    const SurfaceLattice& L = surfaces[s];
    for (int j = 0; j < L.panels_j; ++j)
      wakes[s].strength[0][size_t(j)] = gamma(layout.blocks[s].offset + j * L.panels_i + L.panels_i - 1);
  }
  const SegmentSet W = wake_segments(wakes, opt, 0);
  const InducedVelocity Wv(W, opt, &step_evaluations);  // (one treecode for loads and convection)
  ++steps;
  r.step = steps;
  r.time_s = (steps - 1) * dt_s;
  r.wake_length_chords = r.time_s * V_R_mps / mean_chord_m;
  r.linear_iterations = info.iterations;
  r.matrix_refactorised = info.refactorised;
  const SegmentSet B = bound_segments(layout, surfaces, gamma, opt);
  evaluate_loads(B, Wv, v_colloc, r);
  if (bodies) bodies->add_loads(*onset, load_context(), r);
  check_forces(r);
  r.reference_dynamic_pressure_Pa = load_context().q_Pa();  // the q of every coefficient above
  r.max_wake_speed_mps = advance_wakes(Wv);
  record_evaluations(r);
  fill_wake_snapshots(r);
  const Vec3 F = r.total.force_gff_N;
  r.relative_force_change = F.norm() > 0.0 ? (F - previous_force).norm() / F.norm() : 0.0;
  previous_force = F;
  return r;
}

void SolverImpl::set_geometry(const Configuration& in) {
  const auto& now = config.components();
  const auto& in_c = in.components();
  Validator v;
  v.require(in_c.size() == now.size(), "aero.set_geometry: components = " + std::to_string(in_c.size()) +
                                           ", violated constraint: == component count " +
                                           std::to_string(now.size()));
  v.throw_if_any();
  std::vector<SurfaceLattice> next;
  for (size_t s = 0; s < surfaces.size(); ++s) {  // (bodies keep their meshes)
    const std::string field = "aero.set_geometry: " + config.field(now[s].id);
    const StructuredGrid& g = in_c[s].grid;
    v.require(in_c[s].id == now[s].id && in_c[s].kind == now[s].kind,
              field + ": id " + std::to_string(in_c[s].id.value()) +
                  ", violated constraint: the same component (id and kind) as the solver's");
    v.require(g.ni == surfaces[s].panels_i + 1 && g.nj == surfaces[s].panels_j + 1,
              field + ": ni x nj = " + std::to_string(g.ni) + " x " + std::to_string(g.nj) +
                  ", violated constraint: == " + std::to_string(surfaces[s].panels_i + 1) + " x " +
                  std::to_string(surfaces[s].panels_j + 1));
    v.throw_if_any();
    next.push_back(build_lattice(g, opt, field));
  }
  config = in;
  surfaces = std::move(next);
  guard.build(surfaces, opt.mirror, opt.wake_standoff_fraction);
  for (size_t s = 0; s < surfaces.size(); ++s) {  // the wake stays; its first rows follow the leech
    wakes[s].rows[0] = surfaces[s].shed_line;
    wakes[s].rows[1] = near_wake_row(surfaces[s]);
    set_wake_cores(surfaces[s], wakes[s]);
  }
  matrix_dirty = true;  // (core growth per row unchanged: same dt)
}

void SolverImpl::set_onset_flow(std::shared_ptr<const wind::OnsetFlow> flow) {
  Validator v;
  v.require(flow != nullptr, "aero.set_onset_flow: null, violated constraint: an onset flow");
  v.throw_if_any();
  onset = std::move(flow);
  resolve_references();
  if (bodies) bodies->set_onset(*onset);
  for (size_t s = 0; s < surfaces.size(); ++s) {
    wakes[s].rows[1] = near_wake_row(surfaces[s]);
    wakes[s].core_growth_m_per_row = opt.wake_core_growth_per_chord * V_R_mps * dt_s;
  }
  matrix_dirty = true;  // the near-wake row moved with the new flow / time step
}

void SolverImpl::set_panel_values(ComponentId id, std::vector<double> values, bool source) {
  const std::string what = source ? "aero.set_source_strength" : "aero.set_transpiration";
  Validator v;
  v.require(config.contains(id), what + ": component id = " + std::to_string(id.value()) +
                                     ", violated constraint: 0 <= id < component count " +
                                     std::to_string(config.components().size()));
  v.throw_if_any();
  if (!source && bodies && config.component(id).kind == ComponentKind::kBody) {  // a body's outflow
    const int b = bodies->body_index(id);
    const size_t n = config.component(id).body.panels.size();
    v.require(values.size() == n, what + ": size = " + std::to_string(values.size()) +
                                      ", violated constraint: == panel count " + std::to_string(n));
    for (size_t q = 0; q < values.size() && v.ok(); ++q)
      v.require(std::isfinite(values[q]), what + "[" + std::to_string(q) + "] is not finite");
    v.throw_if_any();
    bodies->set_transpiration(b, values);
    return;
  }
  v.require(
      config.component(id).kind == ComponentKind::kLiftingSurface,
      what + ": component " + config.field(id) + ", violated constraint: a lifting surface or (V_N) a body");
  v.throw_if_any();
  const auto k = size_t(id.value());
  const size_t n = size_t(surfaces[k].panels_i * surfaces[k].panels_j);
  v.require(values.size() == n, what + ": size = " + std::to_string(values.size()) +
                                    ", violated constraint: == panel count " + std::to_string(n));
  for (size_t q = 0; q < values.size() && v.ok(); ++q)
    v.require(std::isfinite(values[q]), what + "[" + std::to_string(q) + "] is not finite");
  v.throw_if_any();
  (source ? source_zeta_mps : transpiration_mps)[k] = std::move(values);
}

}  // namespace telltale::aero
