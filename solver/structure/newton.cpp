// SPDX-License-Identifier: GPL-3.0-or-later
#include "structure/detail/newton.h"

#include <omp.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <Eigen/UmfPackSupport>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>
#include <vector>

#include "core/run.h"
#include "structure/detail/sparse_lu_memory.h"

namespace telltale::structure {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

double inf_norm(const Eigen::VectorXd& v) {
  return v.size() ? v.cwiseAbs().maxCoeff() : 0.0;
}

double max_node_norm(const Eigen::VectorXd& v) {
  double m = 0.0;
  for (Eigen::Index k = 0; k + 2 < v.size(); k += 3) m = std::max(m, v.segment<3>(k).norm());
  return m;
}

// The unsymmetric tangent's LU: UMFPACK (Debian's SuiteSparse), about 5.6x less CPU than
// Eigen's SparseLU on a 40 x 40 grid's 4,800 unknowns (factorise + solve 17 ms against 94 ms,
// one thread), and its residual as small (docs/theory.md §5, "The tangent's factorisation").
// Its large blocks are kept for reuse (structure/detail/sparse_lu_memory.h): fresh pages would
// cost more than the factorisation. Its symbolic analysis (column ordering, elimination tree)
// is done once per sparsity pattern: a membrane's tangent keeps its pattern across Newton iterations and
// coupled steps (the cords and free nodes do not change), so only the numeric factorisation is repeated. One
// cached analysis per pattern, a few patterns per thread (one per sail of a rig).
using TangentLu = Eigen::UmfPackLU<SpMat>;
class PatternLu {
 public:
  TangentLu& for_matrix(const SpMat& k) {
    for (Entry& e : cache_)
      if (e.same_pattern(k)) return *e.lu;
    if (cache_.size() >= 8) cache_.erase(cache_.begin());
    Entry e;
    e.rows = k.rows();
    e.outer.assign(k.outerIndexPtr(), k.outerIndexPtr() + k.outerSize() + 1);
    e.inner.assign(k.innerIndexPtr(), k.innerIndexPtr() + k.nonZeros());
    detail::use_sparse_lu_memory();  // before UMFPACK's first allocation
    e.lu = std::make_unique<TangentLu>();
    e.lu->analyzePattern(k);
    cache_.push_back(std::move(e));
    return *cache_.back().lu;
  }

 private:
  struct Entry {
    Eigen::Index rows = 0;
    std::vector<SpMat::StorageIndex> outer, inner;
    std::unique_ptr<TangentLu> lu;
    bool same_pattern(const SpMat& k) const {
      return k.isCompressed() && k.rows() == rows && static_cast<size_t>(k.nonZeros()) == inner.size() &&
             std::equal(outer.begin(), outer.end(), k.outerIndexPtr()) &&
             std::equal(inner.begin(), inner.end(), k.innerIndexPtr());
    }
  };
  std::vector<Entry> cache_;
};

// Symmetric tangent: LDLT, accepted only with positive pivots; otherwise (follower stiffness,
// indefinite after the eq. 10 peak) the LU. Returns false if the matrix is singular.
bool solve_tangent(const SpMat& k_in, const Eigen::VectorXd& r, bool symmetric, Eigen::VectorXd& dx) {
  SpMat k = k_in;
  k.makeCompressed();
  if (symmetric) {
    Eigen::SimplicialLDLT<SpMat> ldlt(k);
    if (ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0.0).all()) {
      dx = ldlt.solve(r);
      if (dx.allFinite()) return true;
    }
  }
  thread_local PatternLu cache;
  TangentLu& lu = cache.for_matrix(k);
  lu.factorize(k);  // UMFPACK keeps a view of k: factorise and solve while k is alive
  if (lu.info() != Eigen::Success) return false;
  dx = lu.solve(r);
  return dx.allFinite();
}

// From this many unknowns (a 60 x 60 grid) one factorisation of the tangent takes seconds
// (150 x 150: 68 000 unknowns, tens of seconds), and it cannot be interrupted.
constexpr Eigen::Index kCancellableSolveUnknowns = 10000;

// solve_tangent, stoppable by the run's token: during a run with a token, a large solve runs on
// a worker thread that owns copies of its inputs, and the caller waits in 20 ms slices. When
// the token asks to stop, the caller leaves the worker (detached: it finishes in the
// background, or ends with the process; its result is dropped) and throws CancelledError.
// The same computation as inline, with the caller's OpenMP thread count: the same numbers.
bool solve_tangent_cancellable(const SpMat& k, const Eigen::VectorXd& r, bool symmetric,
                               Eigen::VectorXd& dx) {
  if (active_cancel_token() == nullptr || k.rows() < kCancellableSolveUnknowns)
    return solve_tangent(k, r, symmetric, dx);
  struct Job {
    SpMat k;
    Eigen::VectorXd r, dx;
    bool symmetric = false, ok = false, done = false;
    int threads = 1;
    std::mutex mutex;
    std::condition_variable cv;
  };
  auto job = std::make_shared<Job>();
  job->k = k;
  job->r = r;
  job->symmetric = symmetric;
  job->threads = omp_get_max_threads();
  std::thread([job] {
    omp_set_num_threads(job->threads);
    Eigen::VectorXd out;
    const bool ok = solve_tangent(job->k, job->r, job->symmetric, out);
    const std::lock_guard<std::mutex> lock(job->mutex);
    job->dx = std::move(out);
    job->ok = ok;
    job->done = true;
    job->cv.notify_all();
  }).detach();
  std::unique_lock<std::mutex> lock(job->mutex);
  while (!job->cv.wait_for(lock, std::chrono::milliseconds(20), [&] { return job->done; }))
    if (cancel_requested_now())
      throw CancelledError("structure's sparse factorisation (left to end on its own)");
  dx = std::move(job->dx);
  return job->ok;
}

void apply(const Model& m, std::vector<Vec3>& x, const Eigen::VectorXd& dx, double s) {
  for (int k = 0; k < m.node_count(); ++k) {
    const int f = m.free_index[static_cast<size_t>(k)];
    if (f >= 0) x[static_cast<size_t>(k)] += s * dx.segment<3>(3 * f);
  }
}

// One-mode Ritz balance: the amplitude in [lo, hi] where the mode's generalised force changes
// sign (load work = cord work), by doubling then bisection. Returns lo if the load never
// balances inside hi (then Newton starts from the small displacement, as in the paper).
template <class F>
double balance_amplitude(F&& work, double lo, double hi) {
  if (!(work(lo) > 0.0)) return lo;
  double a = lo, b = lo;
  while (b < hi) {
    throw_if_cancelled("structure's initial shape");
    b = std::min(2.0 * b, hi);
    const double w = work(b);
    if (!std::isfinite(w)) return lo;
    if (w <= 0.0) break;
    a = b;
  }
  if (work(b) > 0.0) return lo;
  for (int it = 0; it < 50 && b - a > 1e-6 * b; ++it) {
    throw_if_cancelled("structure's initial shape");
    const double c = 0.5 * (a + b);
    (work(c) > 0.0 ? a : b) = c;
  }
  return 0.5 * (a + b);
}

struct Trial {
  double scale = 0.0;
  double residual = HUGE_VAL;  // |R|_2 after the trial step
  double step = 0.0;
  bool descent = false;
};

// Backtracking on |R|_2 from s0: the Newton direction is a descent direction of |R|^2 for an
// exact tangent, so halving finds a decrease unless the tangent is badly off.
Trial backtrack(const Model& m, const std::vector<Vec3>& x, const NodeLoads& loads, double lf,
                const Eigen::VectorXd& dx, double s0, double r0) {
  Trial best;
  std::vector<Vec3> trial;
  double s = s0;
  for (int ls = 0; ls < 6; ++ls, s *= 0.5) {
    throw_if_cancelled("structure Newton line search");
    trial = x;
    apply(m, trial, dx, s);
    Assembly at;
    assemble(m, trial, loads, AssemblyOptions{false, false, 0.0, lf}, at);
    const double rn = free_residual(m, at).norm();
    if (std::isfinite(rn) && rn < best.residual) best = {s, rn, 0.0, rn < r0};
    if (rn < r0) break;
  }
  return best;
}

std::string unbounded_message(double step, double size) {
  std::ostringstream os;
  os << "unbounded Newton update " << step << " m > 1000 x grid size " << size
     << " m: the sail or part of it is unsupported (mechanism)";
  return os.str();
}

}  // namespace

NewtonUpdate evaluate(const Model& m, const std::vector<Vec3>& x, const NodeLoads& loads, double lf) {
  Assembly a;
  AssemblyOptions o;
  o.tangent = false;
  o.load_factor = lf;
  assemble(m, x, loads, o, a);
  NewtonUpdate u;
  u.residual_before_N = inf_norm(free_residual(m, a));
  u.residual_after_N = u.residual_before_N;
  u.external_scale_N = max_node_norm(a.external_N);
  u.max_strain = a.max_strain;
  if (!std::isfinite(u.residual_before_N)) u.status = SolveStatus::kNonFinite;
  return u;
}

NewtonUpdate newton_update(const Model& m, std::vector<Vec3>& x, const NodeLoads& loads,
                           const SolveOptions& opt, double lf, double damping) {
  NewtonUpdate u;
  Assembly a;
  AssemblyOptions o{true, opt.follower_stiffness, opt.slack_stiffness_fraction, lf};
  assemble(m, x, loads, o, a);
  const Eigen::VectorXd r = free_residual(m, a);
  u.residual_before_N = inf_norm(r);
  u.external_scale_N = max_node_norm(a.external_N);
  u.max_strain = a.max_strain;
  if (!std::isfinite(u.residual_before_N) || !a.external_N.allFinite()) {
    u.status = SolveStatus::kNonFinite;
    u.message = "non-finite node force (check the loads: NaN or Inf pressure/traction)";
    return u;
  }
  SpMat k(3 * m.free_count, 3 * m.free_count);
  k.setFromTriplets(a.triplets.begin(), a.triplets.end());
  const bool symmetric = !(opt.follower_stiffness && !loads.pressure_Pa.empty());
  const double limit = opt.max_step_rel * m.size_m;
  const double r0 = r.norm();
  // Newton first; if its step must be cut by the step limit or backtracking finds no descent
  // near the full step, the tangent is a poor model this far from equilibrium: shift it
  // Levenberg-Marquardt style, K + mu dbar I, which turns the step towards steepest descent
  // and shortens it (a trust region on the node update).
  const double dbar = k.diagonal().cwiseAbs().mean();
  Trial best;
  Eigen::VectorXd dx;
  for (int attempt = 0; attempt < 8; ++attempt) {
    throw_if_cancelled("structure Newton update");
    const double mu = attempt == 0 ? 0.0 : dbar * std::pow(10.0, attempt - 7);
    SpMat km = k;
    if (mu > 0.0)
      for (int d = 0; d < km.rows(); ++d) km.coeffRef(d, d) += mu;
    Eigen::VectorXd step_dx;
    if (!solve_tangent_cancellable(km, r, symmetric, step_dx)) {
      if (attempt > 0) break;
      u.singular = true;
      u.message = "singular tangent stiffness: a node or region has no supporting cords (mechanism)";
      continue;
    }
    const double step = max_node_norm(step_dx);
    // An update a thousand times the sail's size only comes from a near-singular direction.
    if (attempt == 0 && step > 1e3 * m.size_m) {
      u.singular = true;
      u.message = unbounded_message(step, m.size_m);
      continue;
    }
    const double s0 = damping * (step > 0.0 ? std::min(1.0, limit / step) : 1.0);
    Trial t = backtrack(m, x, loads, lf, step_dx, s0, r0);
    t.step = step;
    if (t.residual < best.residual) {
      best = t;
      dx = step_dx;
    }
    if (t.descent && t.scale >= 0.25 * damping && step <= limit) break;  // a good, unclipped step
  }
  if (!std::isfinite(best.residual)) {
    u.status = u.singular ? SolveStatus::kMechanism : SolveStatus::kNonFinite;
    if (!u.singular) u.message = "non-finite residual after the update; state kept at the last finite shape";
    return u;
  }
  const double best_s = best.scale, step = best.step;
  apply(m, x, dx, best_s);
  u.step_scale = best_s;
  u.max_update_m = best_s * step;
  u.residual_after_N = evaluate(m, x, loads, lf).residual_before_N;
  return u;
}

void place_fixed_nodes(const Model& m, std::vector<Vec3>& x) {
  for (int k = 0; k < m.node_count(); ++k)
    if (m.is_fixed(k))
      x[static_cast<size_t>(k)] =
          m.mould.points_gff_m[static_cast<size_t>(k)] + m.prescribed_disp_gff_m[static_cast<size_t>(k)];
}

void apply_initial_shape(const Model& m, const NodeLoads& loads, std::vector<Vec3>& x) {
  x = m.mould.points_gff_m;
  place_fixed_nodes(m, x);
  const double amp = m.spec.initial_normal_displacement_m;
  if (amp <= 0.0 || m.free_count == 0) return;
  // Discrete Poisson problem L phi = 1 on free (unsprung) nodes, phi = 0 on supported ones:
  // the small-deflection shape of a uniformly tensioned membrane under uniform pressure.
  const auto& g = m.mould;
  std::vector<char> held(static_cast<size_t>(m.node_count()), 0);
  for (int k = 0; k < m.node_count(); ++k) held[static_cast<size_t>(k)] = m.is_fixed(k);
  for (const auto& s : m.springs) held[static_cast<size_t>(s.node)] = 1;
  std::vector<Eigen::Triplet<double>> t;
  for (int j = 0; j < g.nj; ++j)
    for (int i = 0; i < g.ni; ++i) {
      const int k = j * g.ni + i;
      if (held[static_cast<size_t>(k)]) {
        t.emplace_back(k, k, 1.0);
        continue;
      }
      const int nb[4][2] = {{i - 1, j}, {i + 1, j}, {i, j - 1}, {i, j + 1}};
      for (const auto& q : nb) {
        if (q[0] < 0 || q[0] >= g.ni || q[1] < 0 || q[1] >= g.nj) continue;  // free edge: Neumann
        t.emplace_back(k, k, 1.0);
        const int kq = q[1] * g.ni + q[0];
        if (!held[static_cast<size_t>(kq)]) t.emplace_back(k, kq, -1.0);
      }
    }
  SpMat lap(m.node_count(), m.node_count());
  lap.setFromTriplets(t.begin(), t.end());
  Eigen::VectorXd rhs(m.node_count());
  for (int k = 0; k < m.node_count(); ++k) rhs[k] = held[static_cast<size_t>(k)] ? 0.0 : 1.0;
  Eigen::SparseLU<SpMat> lu(lap);
  if (lu.info() != Eigen::Success) return;  // e.g. only springs: start from the mould
  const Eigen::VectorXd phi = lu.solve(rhs);
  const double pmax = phi.cwiseAbs().maxCoeff();
  if (!(pmax > 0.0) || !phi.allFinite()) return;
  // Sign: the way the load pushes, i.e. the sign of the work of the mould-state loads on phi n.
  std::vector<Vec3> mode(static_cast<size_t>(m.node_count()), Vec3::Zero());
  for (int k = 0; k < m.node_count(); ++k)
    if (!m.is_fixed(k)) mode[static_cast<size_t>(k)] = phi[k] / pmax * m.mould_normal[static_cast<size_t>(k)];
  const std::vector<Vec3> x0 = x;
  auto work = [&](double a) {  // generalised force of the mode: phi n . R(x0 + a phi n)
    for (size_t k = 0; k < x.size(); ++k) x[k] = x0[k] + a * mode[k];
    Assembly as;
    assemble(m, x, loads, AssemblyOptions{false, false, 0.0, 1.0}, as);
    double w = 0.0;
    for (int k = 0; k < m.node_count(); ++k)
      w += as.force_N.segment<3>(3 * k).dot(mode[static_cast<size_t>(k)]);
    return w;
  };
  double ext = 0.0;
  {
    Assembly as;
    assemble(m, x0, loads, AssemblyOptions{false, false, 0.0, 1.0}, as);
    for (int k = 0; k < m.node_count(); ++k)
      ext += as.external_N.segment<3>(3 * k).dot(mode[static_cast<size_t>(k)]);
  }
  const double sign = ext < 0.0 ? -1.0 : 1.0;
  for (auto& v : mode) v *= sign;
  double a = amp;
  if (m.spec.fit_initial_amplitude && ext != 0.0) a = balance_amplitude(work, amp, m.size_m);
  for (size_t k = 0; k < x.size(); ++k) x[k] = x0[k] + a * mode[k];
}

}  // namespace telltale::structure
