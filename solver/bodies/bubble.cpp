// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodies/bubble.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <Eigen/Dense>

#include "core/legendre.h"

namespace telltale::bodies {
namespace {

// V_N per bubble panel of each mode (columns).
Eigen::MatrixXd mode_matrix(const BubbleSpec& b) {
  Eigen::MatrixXd phi(Eigen::Index(b.panels.size()), b.modes_u * b.modes_v);
  for (size_t k = 0; k < b.panels.size(); ++k) {
    const double u = b.coordinates[k].x();
    const double w = b.edge_exponent > 0.0 ? std::pow(std::max(0.0, 1.0 - u * u), b.edge_exponent) : 1.0;
    for (int i = 0; i < b.modes_u; ++i)
      for (int j = 0; j < b.modes_v; ++j)
        phi(Eigen::Index(k), i * b.modes_v + j) = w * legendre(i, u) * legendre(j, b.coordinates[k].y());
  }
  return phi;
}

std::vector<std::vector<double>> normal_velocity(const BodySolver& s, const BubbleSpec& b,
                                                 const Eigen::VectorXd& vn) {
  std::vector<std::vector<double>> out(size_t(s.body_count()));
  for (int i = 0; i < s.body_count(); ++i) out[size_t(i)].assign(size_t(s.mesh(i).panel_count()), 0.0);
  for (size_t k = 0; k < b.panels.size(); ++k) out[size_t(b.body)][size_t(b.panels[k])] = vn(Eigen::Index(k));
  return out;
}

// Tangential velocity components on the bubble panels, stacked (3 per panel).
Eigen::VectorXd tangential(const BodySolver& s, const Vec3& onset, const BubbleSpec& b,
                           const Eigen::VectorXd& vn) {
  const BodySolution sol = s.solve(onset, normal_velocity(s, b, vn));
  Eigen::VectorXd t(3 * Eigen::Index(b.panels.size()));
  for (size_t k = 0; k < b.panels.size(); ++k) {
    const size_t p = size_t(b.panels[k]);
    t.segment<3>(3 * Eigen::Index(k)) =
        sol.bodies[size_t(b.body)].velocity_gff_mps[p] - vn(Eigen::Index(k)) * s.panels(b.body)[p].normal;
  }
  return t;
}

struct Problem {
  Eigen::MatrixXd phi;        // panels x modes
  Eigen::VectorXd t0;         // tangential velocity at V_N = 0 (3 per panel)
  Eigen::MatrixXd g;          // its change per unit of each mode (3 per panel x modes)
  Eigen::VectorXd area;       // dS of the panels under the pressure condition, 0 in the closure zone
  Eigen::VectorXd area_all;   // dS of every bubble panel (the net outflow)
  Eigen::VectorXd offset;     // w_k: the condition is |V_k|^2 - w_k = q^2 (empty: 0)
  bool fixed_q = false;       // q set, not an unknown
  bool net_zero = true;       // sum V_N dS = 0 kept
  bool outflow_only = false;  // V_N >= 0 on every panel kept
};

// Residual f_k = |V_k|^2 - q^2 and its Jacobian for x = (modes, q).
void evaluate(const Problem& p, const Eigen::VectorXd& x, Eigen::VectorXd& f, Eigen::MatrixXd& J) {
  const Eigen::Index n = p.phi.rows(), m = p.phi.cols();
  const Eigen::VectorXd c = x.head(m), vn = p.phi * c, t = p.t0 + p.g * c;
  f.resize(n);
  J.setZero(n, m + 1);
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Vector3d tk = t.segment<3>(3 * k);
    f(k) = tk.squaredNorm() + vn(k) * vn(k) - (p.offset.size() ? p.offset(k) : 0.0) - x(m) * x(m);
    J.row(k).head(m) = 2.0 * tk.transpose() * p.g.middleRows(3 * k, 3) + 2.0 * vn(k) * p.phi.row(k);
    J(k, m) = p.fixed_q ? 0.0 : -2.0 * x(m);
  }
}

double objective_at(const Problem& p, const Eigen::VectorXd& x) {
  Eigen::VectorXd f;
  Eigen::MatrixXd J;
  evaluate(p, x, f, J);
  return f.dot(p.area.asDiagonal() * f);
}

// The start: q = the mean wall speed and V_N = c P2(u) (zero net outflow), c from a few
// trials. From V_N = 0 Gauss-Newton stalls at a poor minimum: where the wall flow
// stagnates (the rear line) |V|^2 = |t|^2 + V_N^2 has no slope in V_N, while the
// constant-pressure bubble needs its strongest outflow there.
Eigen::VectorXd start(const Problem& p, const BubbleSpec& b, double u) {
  const Eigen::Index n = p.phi.rows(), m = p.phi.cols();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(m + 1);
  for (Eigen::Index k = 0; k < n; ++k) x(m) += p.t0.segment<3>(3 * k).norm() * p.area(k) / p.area.sum();
  if (b.set_speed_mps > 0.0) x(m) = b.set_speed_mps;
  // An open base: from a uniform outflow at the set speed (from V_N = 0 the condition
  // |t|^2 + V_N^2 = q^2 has no slope in V_N where the wall flow stagnates, the transom's middle).
  if (!b.net_zero) {
    x(0) = x(m);
    return x;
  }
  if (b.modes_u < 3) return x;
  Eigen::VectorXd best = x;
  for (double c : {-2.0, -1.0, -0.5, 0.5, 1.0, 2.0}) {
    Eigen::VectorXd trial = x;
    trial(2 * b.modes_v) = c * u;  // the mode P2(u) P0(v)
    if (objective_at(p, trial) < objective_at(p, best)) best = trial;
  }
  return best;
}

}  // namespace

void BubbleSpec::validate(Validator& v, const BodySolver& s) const {
  v.in_range("bubble.body", double(body), 0.0, double(s.body_count() - 1));
  v.in_range("bubble.modes_u", double(modes_u), 1.0, 20.0);
  v.in_range("bubble.modes_v", double(modes_v), 1.0, 20.0);
  v.in_range("bubble.max_iterations", double(max_iterations), 1.0, 1000.0);
  v.in_range("bubble.tolerance", tolerance, 1e-15, 1e-2);
  v.in_range("bubble.recovery_u", recovery_u, 0.0, 0.9);
  v.in_range("bubble.edge_exponent", edge_exponent, 0.0, 2.0);
  v.require(net_zero || set_speed_mps > 0.0,
            "bubble.set_speed_mps = " + std::to_string(set_speed_mps) +
                " m/s, violated constraint: > 0 for an open base (net_zero false: with its pressure free "
                "any uniform outflow would do)");
  if (!v.ok()) return;
  v.require(
      int(panels.size()) > modes_u * modes_v,
      "bubble.panels: " + std::to_string(panels.size()) +
          " panels, violated constraint: more than modes_u x modes_v = " + std::to_string(modes_u * modes_v));
  v.require(coordinates.size() == panels.size(), "bubble.coordinates: " + std::to_string(coordinates.size()) +
                                                     " entries, violated constraint: one per panel (" +
                                                     std::to_string(panels.size()) + ")");
  std::set<int> seen;
  for (int k : panels) {
    v.require(k >= 0 && k < s.mesh(body).panel_count(), "bubble.panels: panel " + std::to_string(k) +
                                                            ", violated constraint: 0 <= panel < " +
                                                            std::to_string(s.mesh(body).panel_count()));
    v.require(seen.insert(k).second, "bubble.panels: panel " + std::to_string(k) + " is listed twice");
  }
  for (const auto& c : coordinates)
    v.require(c.cwiseAbs().maxCoeff() <= 1.0 + 1e-12, "bubble.coordinates: (" + std::to_string(c.x()) + ", " +
                                                          std::to_string(c.y()) +
                                                          "), violated constraint: within [-1, 1]^2");
}

namespace {

Problem make_problem(const BodySolver& s, const Vec3& onset, const BubbleSpec& b) {
  Problem p;
  p.net_zero = b.net_zero;
  p.outflow_only = b.outflow_only;
  p.fixed_q = b.set_speed_mps > 0.0;
  p.phi = mode_matrix(b);
  const Eigen::Index n = p.phi.rows(), m = p.phi.cols();
  p.area.resize(n);
  p.area_all.resize(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    p.area_all(k) = s.panels(b.body)[size_t(b.panels[size_t(k)])].area_m2;
    p.area(k) = std::abs(b.coordinates[size_t(k)].x()) >= b.recovery_u ? p.area_all(k) : 0.0;
  }
  p.t0 = tangential(s, onset, b, Eigen::VectorXd::Zero(n));
  p.g.resize(p.t0.size(), m);
  for (Eigen::Index j = 0; j < m; ++j) p.g.col(j) = tangential(s, onset, b, p.phi.col(j)) - p.t0;
  return p;
}

// One Gauss-Newton step with the net-outflow constraint a.c = 0 (linear in the modes)
// kept exactly by the KKT system.
Eigen::VectorXd constrained_step(const Problem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& f,
                                 const Eigen::MatrixXd& J) {
  const Eigen::Index m = p.phi.cols();
  // An open base: the multiplier's row and column left out (an identity row).
  const Eigen::RowVectorXd a =
      p.net_zero ? Eigen::RowVectorXd(p.area_all.transpose() * p.phi) : Eigen::RowVectorXd::Zero(m);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(m + 2, m + 2);
  K.topLeftCorner(m + 1, m + 1) = J.transpose() * p.area.asDiagonal() * J;
  if (p.fixed_q) K(m, m) = 1.0;  // (its column of J is zero: the step keeps q)
  K.block(0, m + 1, m, 1) = a.transpose();
  K.block(m + 1, 0, 1, m) = a;
  Eigen::VectorXd rhs(m + 2);
  rhs.head(m + 1) = -J.transpose() * (p.area.asDiagonal() * f);
  rhs(m + 1) = -a.dot(x.head(m));
  if (!p.net_zero) K(m + 1, m + 1) = 1.0;
  if (!p.outflow_only) return K.fullPivLu().solve(rhs).head(m + 1);
  // V_N >= 0 on every panel (an open base can only blow out): the step's quadratic model
  // min 1/2 d'Hd + g'd (the KKT system's upper block, H = J'WJ, g = -rhs) subject to
  // phi (c + d) >= 0, by the primal active-set method (Nocedal & Wright alg. 16.3) from
  // d = 0, feasible as x is. The working set's rows are held as equalities in the KKT
  // system; a blocking row joins, a row with a negative multiplier leaves.
  const Eigen::Index n = p.phi.rows(), nk = m + 2;
  const Eigen::VectorXd vn = p.phi * x.head(m);
  std::vector<Eigen::Index> work;
  Eigen::VectorXd d = Eigen::VectorXd::Zero(nk);
  for (int it = 0; it < 4 * int(n) + 20; ++it) {
    // The minimum with the working set's rows as equalities, phi_w (c + D) = 0.
    const Eigen::Index w = Eigen::Index(work.size());
    Eigen::MatrixXd Kw = Eigen::MatrixXd::Zero(nk + w, nk + w);
    Eigen::VectorXd rw(nk + w);
    Kw.topLeftCorner(nk, nk) = K;
    rw.head(nk) = rhs;
    for (Eigen::Index i = 0; i < w; ++i) {
      Kw.block(nk + i, 0, 1, m) = p.phi.row(work[size_t(i)]);
      Kw.block(0, nk + i, m, 1) = p.phi.row(work[size_t(i)]).transpose();
      rw(nk + i) = -vn(work[size_t(i)]);
    }
    const Eigen::VectorXd sol = Kw.fullPivLu().solve(rw);
    const Eigen::VectorXd step = sol.head(nk) - d;
    if (step.head(m + 1).norm() <= 1e-14 * (1.0 + d.head(m + 1).norm())) {
      // Multipliers: the last w entries are -lambda (H D + phi_w' mu = -g, lambda >= 0 at
      // the minimum of the bounded problem).
      Eigen::Index worst = -1;
      double most = 0.0;
      for (Eigen::Index i = 0; i < w; ++i)
        if (sol(nk + i) > most) most = sol(nk + i), worst = i;
      if (worst < 0) break;  // every multiplier >= 0: the constrained minimum
      work.erase(work.begin() + worst);
      continue;
    }
    double alpha = 1.0;
    Eigen::Index block = -1;
    for (Eigen::Index k = 0; k < n; ++k) {
      if (std::find(work.begin(), work.end(), k) != work.end()) continue;
      const double now = vn(k) + p.phi.row(k).dot(d.head(m)), rate = p.phi.row(k).dot(step.head(m));
      if (rate < 0.0 && now + alpha * rate < 0.0) alpha = std::max(0.0, -now / rate), block = k;
    }
    d += alpha * step;
    if (block >= 0)
      work.push_back(block);
    else if (alpha == 1.0 && w == 0)
      break;  // the unconstrained step is feasible
  }
  return d.head(m + 1);
}

// The panels' outflow V_N of the modes in x. An outflow-only base (V_N >= 0) holds its active
// panels at V_N = 0 as equalities of a dense solve, so only to round-off (-8e-17 U was seen
// once the lattice's LU went through OpenBLAS): such a residue, within 1e-12 of the largest
// outflow, is the bound itself and is set to it. Nothing larger is touched: clamping every
// negative value changed the mast's open wake (its Cp_b by 0.04) and broke its symmetry.
Eigen::VectorXd outflow_of(const Problem& p, const Eigen::VectorXd& x) {
  Eigen::VectorXd vn = p.phi * x.head(p.phi.cols());
  if (p.outflow_only && vn.size() > 0) {
    const double roundoff = 1e-12 * vn.cwiseAbs().maxCoeff();
    for (Eigen::Index k = 0; k < vn.size(); ++k)
      if (vn(k) < 0.0 && vn(k) > -roundoff) vn(k) = 0.0;
  }
  return vn;
}

// Gauss-Newton with backtracking from x; returns the steps taken and whether the
// relative decrease of the objective fell below the tolerance.
bool gauss_newton(const Problem& p, const BubbleSpec& b, Eigen::VectorXd& x, int& iterations) {
  Eigen::VectorXd f, ft;
  Eigen::MatrixXd J, Jt;
  evaluate(p, x, f, J);
  double objective = f.dot(p.area.asDiagonal() * f);
  for (iterations = 0; iterations < b.max_iterations;) {
    const Eigen::VectorXd dx = constrained_step(p, x, f, J);
    double step = 1.0, trial = objective;
    for (int tries = 0; tries < 30; ++tries, step *= 0.5) {
      evaluate(p, x + step * dx, ft, Jt);
      trial = ft.dot(p.area.asDiagonal() * ft);
      if (trial <= objective) break;
    }
    ++iterations;
    if (trial > objective) return true;  // no descent left: a minimum to round-off
    x += step * dx;
    f = ft;
    J = Jt;
    const double decrease = (objective - trial) / std::max(objective, 1e-300);
    objective = trial;
    if (decrease <= b.tolerance) return true;
  }
  return false;
}

}  // namespace

BubbleSolution solve_with_bubble(const BodySolver& s, const Vec3& onset, const BubbleSpec& b) {
  Validator v;
  b.validate(v, s);
  v.positive("bodies.onset speed", onset.norm(), " m/s");
  v.throw_if_any();
  const Problem p = make_problem(s, onset, b);
  const Eigen::Index n = p.phi.rows(), m = p.phi.cols();
  Eigen::VectorXd x = start(p, b, onset.norm());
  BubbleSolution out;
  if (gauss_newton(p, b, x, out.iterations)) {
    out.termination = BubbleSolution::Termination::kConverged;
  } else {
    std::ostringstream os;
    os << "bubble: the objective still fell after " << out.iterations
       << " Gauss-Newton steps, violated constraint: relative decrease <= " << b.tolerance;
    out.message = os.str();
  }
  const Eigen::VectorXd vn = outflow_of(p, x);
  out.outflow_mps.assign(vn.data(), vn.data() + n);
  out.flow = s.solve(onset, normal_velocity(s, b, vn));
  out.cp_bubble = 1.0 - x(m) * x(m) / onset.squaredNorm();
  double sum = 0.0;
  for (Eigen::Index k = 0; k < n; ++k) {
    const double d = out.flow.bodies[size_t(b.body)].cp[size_t(b.panels[size_t(k)])] - out.cp_bubble;
    sum += d * d * p.area(k);
  }
  out.cp_rms_deviation = std::sqrt(sum / p.area.sum());
  return out;
}

struct CoupledBubble::Model {
  Problem p;
  Eigen::VectorXd x;  // modes and q_b
};

CoupledBubble::CoupledBubble(const BodySolver& s, const Vec3& onset, const BubbleSpec& b)
    : model_(std::make_shared<Model>()), spec_(b) {
  Validator v;
  b.validate(v, s);
  v.positive("bodies.onset speed", onset.norm(), " m/s");
  v.throw_if_any();
  model_->p = make_problem(s, onset, b);
  model_->x = start(model_->p, b, onset.norm());
  const Eigen::VectorXd vn = outflow_of(model_->p, model_->x);
  outflow_.assign(vn.data(), vn.data() + vn.size());
}

const std::vector<double>& CoupledBubble::update(const std::vector<Vec3>& t, double relaxation) {
  Problem& p = model_->p;
  const Eigen::Index n = p.phi.rows(), m = p.phi.cols();
  Validator v;
  v.require(Eigen::Index(t.size()) == n, "bubble.update: " + std::to_string(t.size()) +
                                             " velocities, violated constraint: one per bubble panel (" +
                                             std::to_string(n) + ")");
  v.in_range("bubble.update relaxation", relaxation, 1e-3, 1.0);
  v.throw_if_any();
  Eigen::VectorXd now(3 * n);
  for (Eigen::Index k = 0; k < n; ++k) now.segment<3>(3 * k) = t[size_t(k)];
  p.t0 = now - p.g * model_->x.head(m);  // the model through the run's velocities
  Eigen::VectorXd x = model_->x;
  int iterations = 0;
  gauss_newton(p, spec_, x, iterations);
  model_->x += relaxation * (x - model_->x);
  const Eigen::VectorXd vn = outflow_of(p, model_->x);
  outflow_.assign(vn.data(), vn.data() + n);
  return outflow_;
}

void CoupledBubble::set_condition(const std::vector<double>& offset_m2ps2, double bubble_speed_mps) {
  Problem& p = model_->p;
  Validator v;
  v.require(Eigen::Index(offset_m2ps2.size()) == p.phi.rows(),
            "bubble.offset: " + std::to_string(offset_m2ps2.size()) +
                " entries, violated constraint: one per bubble panel (" + std::to_string(p.phi.rows()) + ")");
  v.positive("bubble.speed", bubble_speed_mps, " m/s");
  v.throw_if_any();
  p.offset = Eigen::Map<const Eigen::VectorXd>(offset_m2ps2.data(), Eigen::Index(offset_m2ps2.size()));
  p.fixed_q = true;
  model_->x(model_->x.size() - 1) = bubble_speed_mps;
}

void CoupledBubble::carry_modes(const CoupledBubble& from) {
  if (from.model_->x.size() != model_->x.size()) return;
  const Problem& p = model_->p;
  Eigen::VectorXd x = from.model_->x;
  const Eigen::Index m = p.phi.cols();
  if (p.net_zero) {  // the nearest modes with a zero net outflow
    const Eigen::VectorXd a = p.phi.transpose() * p.area_all;
    if (a.squaredNorm() > 0.0) x.head(m) -= a * (a.dot(x.head(m)) / a.squaredNorm());
  }
  model_->x = x;
  const Eigen::VectorXd vn = outflow_of(p, x);
  outflow_.assign(vn.data(), vn.data() + vn.size());
}

double CoupledBubble::bubble_speed_mps() const {
  return std::abs(model_->x(model_->x.size() - 1));
}

BubbleSpec mast_lee_bubble(const BodySolver& s, int body, const Vec3& onset, const Vec3& axis_point,
                           double separation_rad, double z_top) {
  return mast_lee_bubble(s, body, onset, axis_point, std::array<double, 2>{separation_rad, separation_rad},
                         z_top);
}

BubbleSpec mast_lee_bubble(const BodySolver& s, int body, const Vec3& onset, const Vec3& axis_point,
                           const std::array<double, 2>& separation_rad, double z_top) {
  BubbleSpec b;
  b.body = body;
  const Vec3 along = Vec3(onset.x(), onset.y(), 0.0).normalized();
  const Vec3 across = Vec3::UnitZ().cross(along);
  double z_min = 1e300, z_max = -1e300;
  std::vector<double> angle, height;
  for (int k = 0; k < s.mesh(body).panel_count(); ++k) {
    const Panel& p = s.panels(body)[size_t(k)];
    if (std::abs(p.normal.z()) > 1e-6 || p.centroid_gff_m.z() > z_top) continue;
    const double theta = std::atan2(p.normal.dot(across), -p.normal.dot(along));  // 0 upstream
    const double sep = separation_rad[theta > 0 ? 1 : 0];
    if (std::abs(theta) < sep) continue;
    b.panels.push_back(k);
    // across the bubble: from one separation line (-1) through the rear (0) to the other
    angle.push_back((theta > 0 ? M_PI - theta : -M_PI - theta) / (M_PI - sep));
    height.push_back(p.centroid_gff_m.z() - axis_point.z());
    z_min = std::min(z_min, height.back());
    z_max = std::max(z_max, height.back());
  }
  for (size_t k = 0; k < b.panels.size(); ++k)
    b.coordinates.emplace_back(-angle[k],
                               z_max > z_min ? 2.0 * (height[k] - z_min) / (z_max - z_min) - 1.0 : 0.0);
  return b;
}

}  // namespace telltale::bodies
