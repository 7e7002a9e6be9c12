// SPDX-License-Identifier: GPL-3.0-or-later
// The steady mode (docs/theory.md §3): one solve with a fixed wake along the local onset
// flow, optionally relaxed; the same matrix, right-hand side and loads as a time step.
#include <algorithm>
#include <cmath>

#include "aero/detail/solver_impl.h"
#include "aero/detail/steady_wake.h"

namespace telltale::aero {

double steady_wake_length_chords(double force_tolerance) {
  return std::min(0.5 / force_tolerance, 1e6);
}

std::vector<double> steady_row_distances(double first_m, double length_m, int rows) {
  std::vector<double> d(size_t(std::max(rows, 1)));
  const int n = static_cast<int>(d.size());
  if (n == 1 || first_m * n >= length_m) {
    for (int k = 0; k < n; ++k) d[size_t(k)] = length_m * (k + 1) / n;
    return d;
  }
  // Growth ratio r > 1 with first (r^n - 1) / (r - 1) = length (bisection: monotone in r).
  double lo = 1.0, hi = 2.0;
  auto total = [&](double r) { return first_m * (std::pow(r, n) - 1.0) / (r - 1.0); };
  while (total(hi) < length_m) hi *= 2.0;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (total(mid) < length_m ? lo : hi) = mid;
  }
  const double r = 0.5 * (lo + hi);
  double step = first_m, at = 0.0;
  for (int k = 0; k < n; ++k, step *= r) d[size_t(k)] = (at += step);
  d.back() = length_m;
  return d;
}

Wake straight_wake(const SurfaceLattice& L, const std::vector<Vec3>& dir, const std::vector<double>& distance,
                   const SurfaceGuard& guard) {
  Wake w;
  w.points_per_row = static_cast<int>(L.shed_line.size());
  w.rows.push_back(L.shed_line);
  for (double d : distance) {
    std::vector<Vec3> row(L.shed_line.size());
    for (size_t j = 0; j < row.size(); ++j) {
      row[j] = L.shed_line[j] + d * dir[j];
      guard.keep_outside(w.rows.back()[j], row[j]);
    }
    w.rows.push_back(std::move(row));
  }
  w.previous_velocity.resize(w.rows.size());
  w.strength.assign(distance.size(), std::vector<double>(size_t(L.panels_j), 0.0));
  w.matrix_rows = static_cast<int>(distance.size());
  set_wake_cores(L, w);
  return w;
}

double relax_wake_lines(Wake& w, const std::vector<Vec3>& v, const SurfaceGuard& guard, double factor) {
  const size_t np = size_t(w.points_per_row);
  const std::vector<std::vector<Vec3>> old = w.rows;
  // Row 1 stays: the near-wake row along the onset flow, as a time step prescribes it.
  for (size_t k = 2; k < w.rows.size(); ++k)
    for (size_t j = 0; j < np; ++j) {
      const Vec3 seg = old[k][j] - old[k - 1][j];
      const Vec3 u = v[(k - 1) * np + j] + v[k * np + j];
      Vec3 to = w.rows[k - 1][j] + (u.norm() > 0.0 ? Vec3(seg.norm() * u.normalized()) : seg);
      guard.keep_outside(w.rows[k - 1][j], to);
      w.rows[k][j] = to;
    }
  double moved = 0.0;
  for (size_t k = 2; k < w.rows.size(); ++k)
    for (size_t j = 0; j < np; ++j) {
      Vec3 to = old[k][j] + factor * (w.rows[k][j] - old[k][j]);
      if (factor < 1.0) guard.keep_outside(w.rows[k - 1][j], to);
      moved = std::max(moved, (to - old[k][j]).norm());
      w.rows[k][j] = to;
    }
  return moved;
}

void set_steady_strengths(Wake& w, const std::vector<double>& te) {
  for (auto& row : w.strength) row = te;
}

void SolverImpl::build_steady_wakes() {
  const double length = steady_wake_length_chords(opt.force_tolerance) * mean_chord_m;
  const std::vector<double> d = steady_row_distances(V_R_mps * dt_s, length, opt.steady_wake_rows);
  for (size_t s = 0; s < surfaces.size(); ++s) {
    const SurfaceLattice& L = surfaces[s];
    std::vector<Vec3> dir(L.shed_line.size());
    for (size_t j = 0; j < dir.size(); ++j) {
      const Vec3 u = onset->apparent_velocity_gff_mps(L.shed_line[j].z());
      dir[j] = u.norm() > 0.0 ? Vec3(u.normalized()) : Vec3(Vec3::UnitX());
    }
    wakes[s] = straight_wake(L, dir, d, guard);
    wakes[s].rows[1] = near_wake_row(L);  // the time step's (|V_A(z)| dt: a gradient makes it uneven)
    // Cores growing with the distance travelled, as a shed wake's with its age (a wake
    // without them read 4.5e-4 higher than the time-stepped free wake on the AR-3 sail of
    // tests/aero/steady_mode_test.cpp).
    wakes[s].core_growth_m_per_row = opt.wake_core_growth_per_chord * V_R_mps * dt_s;
    wakes[s].point_row_age.assign(1, 0.0);
    for (double x : d) wakes[s].point_row_age.push_back(x / (V_R_mps * dt_s));
  }
}

void SolverImpl::relax_steady_wakes() {
  std::vector<size_t> first;
  const std::vector<Vec3> pts = wake_points(first);
  const SegmentSet W = wake_segments(wakes, opt, 0);
  const std::vector<Vec3> v = off_body_velocity(InducedVelocity(W, opt, &step_evaluations), pts);
  for (size_t s = 0; s < wakes.size(); ++s) {
    const size_t end = s + 1 < wakes.size() ? first[s + 1] : pts.size();
    relax_wake_lines(wakes[s], std::vector<Vec3>(v.begin() + long(first[s]), v.begin() + long(end)), guard,
                     kSteadyWakeRelaxationFactor);
  }
}

StepResult SolverImpl::steady_step() {
  step_evaluations = {};
  if (matrix_dirty) {  // first step, new geometry or onset flow: a straight wake again
    build_steady_wakes();
    steady_relaxations_done = 0;
  } else if (steady_relaxations_done < opt.steady_wake_relaxations) {
    relax_steady_wakes();  // with the strengths of the previous solve
    ++steady_relaxations_done;
    matrix_dirty = true;
  }
  if (matrix_dirty) {  // the same switch as a time step's (aero::uses_matrix_free)
    matrix_free.reset();
    if (uses_matrix_free(opt, layout.unknowns, bodies != nullptr)) {
      matrix_free = std::make_unique<MatrixFreeSystem>(layout, surfaces, wakes, opt);
      linear = LinearSolver{};  // no dense matrix kept beside it
    } else {
      linear.set_matrix(assemble_matrix(layout, surfaces, wakes, opt));
    }
    matrix_dirty = false;
  }
  StepResult r;
  std::vector<Vec3> v_colloc;
  const Eigen::VectorXd b = right_hand_side(SegmentSet{}, v_colloc);  // the whole wake is in the matrix
  SolveInfo info;
  const Eigen::VectorXd g = matrix_free ? solve_matrix_free(b, info) : linear.solve(b, gamma, opt, info);
  check_ring_strengths(g);
  gamma = g;
  gamma_prev = g;  // steady: no dGamma/dt term
  for (size_t s = 0; s < surfaces.size(); ++s) {
    const SurfaceLattice& L = surfaces[s];
    std::vector<double> te(size_t(L.panels_j));
    for (int j = 0; j < L.panels_j; ++j)
      te[size_t(j)] = gamma(layout.blocks[s].offset + j * L.panels_i + L.panels_i - 1);
    set_steady_strengths(wakes[s], te);
  }
  const SegmentSet W = wake_segments(wakes, opt, 0);
  ++steps;
  r.step = steps;
  r.time_s = 0.0;
  r.wake_length_chords = steady_wake_length_chords(opt.force_tolerance);
  r.linear_iterations = info.iterations;
  r.matrix_refactorised = info.refactorised;
  evaluate_loads(bound_segments(layout, surfaces, gamma, opt), InducedVelocity(W, opt, &step_evaluations),
                 v_colloc, r);
  record_evaluations(r);
  check_forces(r);
  r.reference_dynamic_pressure_Pa = load_context().q_Pa();
  fill_wake_snapshots(r);
  const Vec3 F = r.total.force_gff_N;
  r.relative_force_change = F.norm() > 0.0 ? (F - previous_force).norm() / F.norm() : 0.0;
  previous_force = F;
  return r;
}

}  // namespace telltale::aero
