// SPDX-License-Identifier: GPL-3.0-or-later
#include "structure/detail/assembly.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace telltale::structure {
namespace {

using Mat3 = Eigen::Matrix3d;

Mat3 skew(const Vec3& v) {
  Mat3 s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

class Adder {
 public:
  Adder(const Model& m, Assembly& a) : m_(m), a_(a) {}
  void force(int node, const Vec3& f) { a_.force_N.segment<3>(3 * node) += f; }
  void external(int node, const Vec3& f) {
    a_.force_N.segment<3>(3 * node) += f;
    a_.external_N.segment<3>(3 * node) += f;
  }
  /// K(row node, col node) += blk (only free-free blocks are kept).
  void stiff(int r, int c, const Mat3& blk) {
    const int fr = m_.free_index[static_cast<size_t>(r)], fc = m_.free_index[static_cast<size_t>(c)];
    if (fr < 0 || fc < 0) return;
    for (int p = 0; p < 3; ++p)
      for (int q = 0; q < 3; ++q)
        if (blk(p, q) != 0.0) a_.triplets.emplace_back(3 * fr + p, 3 * fc + q, blk(p, q));
  }
  /// Two-node element with force T e on a (e from a to b), stiffness k.
  void pair(int na, int nb, const Vec3& f_a, const Mat3& k, bool tangent) {
    force(na, f_a);
    force(nb, -f_a);
    if (!tangent) return;
    stiff(na, na, k);
    stiff(nb, nb, k);
    stiff(na, nb, -k);
    stiff(nb, na, -k);
  }

 private:
  const Model& m_;
  Assembly& a_;
};

void add_cords(const Model& m, const std::vector<Vec3>& x, const AssemblyOptions& o, Adder& add,
               double& max_strain) {
  const double pr = m.spec.poisson_ratio;
  for (const Cord& c : m.cords) {
    if (c.rest_length_m <= 0.0 || c.strength_N <= 0.0) continue;
    const Vec3 d = x[static_cast<size_t>(c.b)] - x[static_cast<size_t>(c.a)];
    const double l = d.norm();
    if (l <= 0.0) continue;
    const Vec3 e = d / l;
    const double eps = l / c.rest_length_m - 1.0;
    max_strain = std::max(max_strain, eps);
    double dT = 0.0;
    const double t = cord_tension_N(c.strength_N, pr, eps, &dT);
    Mat3 k = Mat3::Zero();
    if (o.tangent) {
      const Mat3 ee = e * e.transpose();
      if (eps > 0.0) {
        // material (dT/dl e e^T) + geometric (T/l (I - e e^T)) stiffness
        k = dT / c.rest_length_m * ee + t / l * (Mat3::Identity() - ee);
      } else {
        // slack: tangent-only regularisation so that a slack node is not singular
        k = o.slack_stiffness_fraction * c.strength_N / c.rest_length_m * Mat3::Identity();
      }
    }
    add.pair(c.a, c.b, t * e, k, o.tangent);
  }
}

}  // namespace

std::vector<double> node_area_m2(const StructuredGrid& g, const std::vector<Vec3>& x) {
  std::vector<double> area(static_cast<size_t>(g.ni * g.nj), 0.0);
  for (int j = 0; j + 1 < g.nj; ++j)
    for (int i = 0; i + 1 < g.ni; ++i) {
      const double a = 0.25 * cell_area_vector(g, x, i, j).norm();
      for (int k : {j * g.ni + i, j * g.ni + i + 1, (j + 1) * g.ni + i + 1, (j + 1) * g.ni + i})
        area[static_cast<size_t>(k)] += a;
    }
  return area;
}

namespace {

// Follower pressure (docs/theory.md §5, Figure 7): F_k = p_k A_k n_k with A_k the quarter-cell
// tributary area and n_k the unit mean of the adjacent cell area vectors. For a string this is
// P x (sum of the two half-cords) along the bisector, for which T = P R holds exactly.
void add_pressure(const Model& m, const std::vector<Vec3>& x, const NodeLoads& loads,
                  const AssemblyOptions& o, Adder& add) {
  const auto& g = m.mould;
  const int n = m.node_count();
  const bool has_p = !loads.pressure_Pa.empty(), has_f = !loads.friction_traction_gff_Pa.empty();
  if (!has_p && !has_f) return;
  std::vector<Vec3> s(static_cast<size_t>(n), Vec3::Zero());
  const std::vector<double> area = node_area_m2(g, x);
  const int ncell = g.panel_count();
  std::vector<Vec3> av(static_cast<size_t>(ncell));
  auto corners = [&](int i, int j) {
    return std::array<int, 4>{j * g.ni + i, j * g.ni + i + 1, (j + 1) * g.ni + i + 1, (j + 1) * g.ni + i};
  };
  for (int j = 0; j + 1 < g.nj; ++j)
    for (int i = 0; i + 1 < g.ni; ++i) {
      const Vec3 a = cell_area_vector(g, x, i, j);
      av[static_cast<size_t>(j * (g.ni - 1) + i)] = a;
      for (int k : corners(i, j)) {
        s[static_cast<size_t>(k)] += 0.25 * a;
      }
    }
  for (int k = 0; k < n; ++k) {
    const double sn = s[static_cast<size_t>(k)].norm();
    const Vec3 nk = sn > 0 ? Vec3(s[static_cast<size_t>(k)] / sn) : Vec3::Zero();
    Vec3 f = Vec3::Zero();
    if (has_p)
      f += o.load_factor * loads.pressure_Pa[static_cast<size_t>(k)] * area[static_cast<size_t>(k)] * nk;
    if (has_f)
      f += o.load_factor * area[static_cast<size_t>(k)] *
           loads.friction_traction_gff_Pa[static_cast<size_t>(k)];
    add.external(k, f);
  }
  if (!o.tangent || !o.follower_stiffness || !has_p) return;
  // dF_k/dx_m = lambda p_k [ n_k ahat_c^T / 4 + A_k (I - n n^T) / (4 |s_k|) ] da_c/dx_m, with
  // a_c = (d1 x d2)/2: da/dx1 = [d2]x/2, da/dx3 = -[d2]x/2, da/dx2 = -[d1]x/2, da/dx4 = [d1]x/2.
  // (Friction is tangential and small: its load stiffness is left out.)
  for (int j = 0; j + 1 < g.nj; ++j)
    for (int i = 0; i + 1 < g.ni; ++i) {
      const auto c = corners(i, j);
      const Vec3& a = av[static_cast<size_t>(j * (g.ni - 1) + i)];
      const double an = a.norm();
      if (an <= 0.0) continue;
      const Vec3 d1 = x[static_cast<size_t>(c[2])] - x[static_cast<size_t>(c[0])];
      const Vec3 d2 = x[static_cast<size_t>(c[3])] - x[static_cast<size_t>(c[1])];
      const std::array<Mat3, 4> da = {0.5 * skew(d2), -0.5 * skew(d1), -0.5 * skew(d2), 0.5 * skew(d1)};
      for (int k : c) {
        const double pk = o.load_factor * loads.pressure_Pa[static_cast<size_t>(k)];
        const double sn = s[static_cast<size_t>(k)].norm();
        if (pk == 0.0 || sn <= 0.0 || m.is_fixed(k)) continue;
        const Vec3 nk = s[static_cast<size_t>(k)] / sn;
        const Mat3 mk = 0.25 * (nk * (a / an).transpose() +
                                area[static_cast<size_t>(k)] / sn * (Mat3::Identity() - nk * nk.transpose()));
        for (int q = 0; q < 4; ++q)
          add.stiff(k, c[static_cast<size_t>(q)], -pk * mk * da[static_cast<size_t>(q)]);
      }
    }
}

void add_battens(const Model& m, const std::vector<Vec3>& x, const AssemblyOptions& o, Adder& add) {
  for (const auto& t : m.batten_triples) {
    // f = -K u with K_pq = EI span w_p w_q P_perp (linear beam about the mould shape)
    Vec3 curv = Vec3::Zero();
    for (int q = 0; q < 3; ++q) {
      const auto k = static_cast<size_t>(t.nodes[static_cast<size_t>(q)]);
      curv += t.weights[static_cast<size_t>(q)] * (x[k] - m.mould.points_gff_m[k]);
    }
    const Vec3 pc = t.ei_span * (t.p_perp * curv);
    for (int p = 0; p < 3; ++p) {
      add.force(t.nodes[static_cast<size_t>(p)], -t.weights[static_cast<size_t>(p)] * pc);
      if (!o.tangent) continue;
      for (int q = 0; q < 3; ++q)
        add.stiff(
            t.nodes[static_cast<size_t>(p)], t.nodes[static_cast<size_t>(q)],
            t.ei_span * t.weights[static_cast<size_t>(p)] * t.weights[static_cast<size_t>(q)] * t.p_perp);
    }
  }
  for (const auto& s : m.batten_struts) {
    // constant compression: tension -P, geometric stiffness only (-P/l)(I - e e^T)
    const Vec3 d = x[static_cast<size_t>(s.b)] - x[static_cast<size_t>(s.a)];
    const double l = d.norm();
    if (l <= 0.0) continue;
    const Vec3 e = d / l;
    const Mat3 k = -s.compression_N / l * (Mat3::Identity() - e * e.transpose());
    add.pair(s.a, s.b, -s.compression_N * e, k, o.tangent);
  }
}

void add_springs_and_weight(const Model& m, const std::vector<Vec3>& x, const AssemblyOptions& o,
                            Adder& add) {
  for (const auto& s : m.springs) {
    add.force(s.node, -s.stiffness_N_per_m * (x[static_cast<size_t>(s.node)] - s.anchor_gff_m));
    if (o.tangent) add.stiff(s.node, s.node, s.stiffness_N_per_m * Mat3::Identity());
  }
  if (m.spec.areal_mass_kg_m2 <= 0.0) return;
  for (int k = 0; k < m.node_count(); ++k)  // weight on the (conserved) mould area
    add.external(k, o.load_factor * m.spec.areal_mass_kg_m2 * m.mould_area_m2[static_cast<size_t>(k)] *
                        m.spec.gravity_gff_ms2);
}

}  // namespace

double cord_tension_N(double ae, double pr, double eps, double* dT) {
  if (!(eps > 0.0)) {
    if (dT) *dT = 0.0;
    return 0.0;
  }
  if (dT) *dT = ae * (1.0 - 2.0 * pr * eps);
  return ae * (1.0 - pr * eps) * eps;  // paper eq. 10
}

void assemble(const Model& m, const std::vector<Vec3>& x, const NodeLoads& loads, const AssemblyOptions& o,
              Assembly& out) {
  const int n = m.node_count();
  out.force_N = Eigen::VectorXd::Zero(3 * n);
  out.external_N = Eigen::VectorXd::Zero(3 * n);
  out.triplets.clear();
  out.max_strain = -1.0;
  Adder add(m, out);
  add_cords(m, x, o, add, out.max_strain);
  add_pressure(m, x, loads, o, add);
  add_battens(m, x, o, add);
  add_springs_and_weight(m, x, o, add);
}

Eigen::VectorXd free_residual(const Model& m, const Assembly& a) {
  Eigen::VectorXd r(3 * m.free_count);
  for (int k = 0; k < m.node_count(); ++k) {
    const int f = m.free_index[static_cast<size_t>(k)];
    if (f >= 0) r.segment<3>(3 * f) = a.force_N.segment<3>(3 * k);
  }
  return r;
}

}  // namespace telltale::structure
