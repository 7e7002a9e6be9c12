// SPDX-License-Identifier: GPL-3.0-or-later
// The treecode's expansions (aero/detail/treecode_expansion.h).
//
// Segment velocity as the curl of three Laplace potentials: with phi(x, y) = 1 / |x - y|,
//   v_a(x) = -(1 / 4 pi) eps_abc d_c Psi_b(x),  Psi_b(x) = sum Gamma int dl_b phi(x, y).
// About a source centre c (y = c + s), phi(x, c + s) = sum_k a_k(x, c) s^k with the Taylor
// coefficients a_k = D_y^k phi / k! (multi-indices k, |k| <= p), which obey (Lindsay &
// Krasny, J. Comput. Phys. 172, 2001), with R = x - c:
//   |k| |R|^2 a_k = (2|k| - 1) sum_i R_i a_{k - e_i} - (|k| - 1) sum_i a_{k - 2 e_i}.
// Source moments m_bk = sum Gamma l_b int s^k dt along each segment (Gauss-Legendre, exact
// to degree p), so Psi_b = sum_k a_k m_bk. Far clusters (source S, target T, centres c_s,
// c_t): the local expansion Psi_b(c_t + t) = sum_j L_bj t^j with
//   L_bj = sum_{|j| + |k| <= p} (-1)^|j| C(k + j, j) a_{k + j}(c_t - c_s) m_bk      (M2L),
// shifted down the target tree (L2L, binomial), and at a point
//   d_c Psi_b = sum_j j_c t^(j - e_c) L_bj                                           (L2P).
// One point alone (velocity_at): v_a = (1 / 4 pi) eps_abc sum_k (k_c + 1) a_{k + e_c} m_bk.
#include "aero/detail/treecode_expansion.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>

#include "core/constants.h"
#include "core/legendre.h"

namespace telltale::aero::tree {

Tables::Tables(int order) : p(order), P(order + 1) {
  lut.assign(size_t((P + 1) * (P + 1) * (P + 1)), -1);
  for (int n = 0; n <= P; ++n)
    for (int i = n; i >= 0; --i)
      for (int j = n - i; j >= 0; --j) {
        lut[size_t((i * (P + 1) + j) * (P + 1) + (n - i - j))] = static_cast<int>(e.size());
        e.push_back({i, j, n - i - j});
        if (n <= p) count_p = static_cast<int>(e.size());
      }
  count_P = static_cast<int>(e.size());
  for (const auto& k : e) {
    std::array<int, 3> m1{}, m2{}, p1{};
    for (int c = 0; c < 3; ++c) {
      auto a = k, b = k, d = k;
      a[size_t(c)] -= 1;
      b[size_t(c)] -= 2;
      d[size_t(c)] += 1;
      m1[size_t(c)] = id(a[0], a[1], a[2]);
      m2[size_t(c)] = id(b[0], b[1], b[2]);
      p1[size_t(c)] = id(d[0], d[1], d[2]);
    }
    minus1.push_back(m1);
    minus2.push_back(m2);
    plus1.push_back(p1);
    const int n = k[0] + k[1] + k[2];
    c1.push_back(n > 0 ? (2.0 * n - 1.0) / n : 0.0);
    c2.push_back(n > 0 ? (n - 1.0) / n : 0.0);
  }
  for (const auto& k : e) deg.push_back(k[0] + k[1] + k[2]);
  auto binom = [](int n, int r) {
    double b = 1.0;
    for (int q = 1; q <= r; ++q) b = b * (n - r + q) / q;
    return b;
  };
  for (int j = 0; j < count_p; ++j)
    for (int k = 0; k < count_p; ++k) {
      const auto &J = e[size_t(j)], &K = e[size_t(k)];
      const int nj = J[0] + J[1] + J[2], nk = K[0] + K[1] + K[2];
      if (nj + nk <= p) {
        const double c = binom(J[0] + K[0], J[0]) * binom(J[1] + K[1], J[1]) * binom(J[2] + K[2], J[2]);
        if (k == 0) m2l_off.push_back(static_cast<int>(m2l_n.size()));
        m2l_n.push_back(id(J[0] + K[0], J[1] + K[1], J[2] + K[2]));
        m2l_c.push_back(nj % 2 == 0 ? c : -c);
      }
      if (J[0] <= K[0] && J[1] <= K[1] && J[2] <= K[2])
        shift.push_back({j, k, id(K[0] - J[0], K[1] - J[1], K[2] - J[2]),
                         binom(K[0], J[0]) * binom(K[1], J[1]) * binom(K[2], J[2])});
    }
  count.assign(size_t(P + 1), 0);
  for (const auto& k : e) ++count[size_t(k[0] + k[1] + k[2])];
  for (int q = 1; q <= P; ++q) count[size_t(q)] += count[size_t(q - 1)];
  m2l_count.assign(size_t(p + 1), 0);
  for (int q = 0; q <= p; ++q)
    for (int j = 0; j < count[size_t(q)]; ++j) m2l_count[size_t(q)] += count[size_t(q - deg[size_t(j)])];
}

void Tables::taylor(const Vec3& R, int count, double* a) const {
  const double ir2 = 1.0 / R.squaredNorm();
  a[0] = std::sqrt(ir2);
  for (int q = 1; q < count; ++q) {
    const auto& m1 = minus1[size_t(q)];
    const auto& m2 = minus2[size_t(q)];
    double s1 = 0.0, s2 = 0.0;
    for (int c = 0; c < 3; ++c) {
      if (m1[size_t(c)] >= 0) s1 += R(c) * a[m1[size_t(c)]];
      if (m2[size_t(c)] >= 0) s2 += a[m2[size_t(c)]];
    }
    a[q] = (c1[size_t(q)] * s1 - c2[size_t(q)] * s2) * ir2;
  }
}

void Tables::monomials(const Vec3& x, double* m, int n) const {
  std::array<double, kMaxOrder + 1> px, py, pz;
  px[0] = py[0] = pz[0] = 1.0;
  for (int n = 1; n <= p; ++n) {
    px[size_t(n)] = px[size_t(n - 1)] * x(0);
    py[size_t(n)] = py[size_t(n - 1)] * x(1);
    pz[size_t(n)] = pz[size_t(n - 1)] * x(2);
  }
  const int last = n < 0 ? count_p : std::min(n, count_p);
  for (int q = 0; q < last; ++q) {
    const auto& k = e[size_t(q)];
    m[q] = px[size_t(k[0])] * py[size_t(k[1])] * pz[size_t(k[2])];
  }
}

const Tables& tables(int order) {
  static std::array<std::once_flag, kMaxOrder + 1> once;
  static std::array<std::unique_ptr<Tables>, kMaxOrder + 1> t;
  std::call_once(once[size_t(order)], [&] { t[size_t(order)] = std::make_unique<Tables>(order); });
  return *t[size_t(order)];
}

void gauss(int n, std::vector<double>& t, std::vector<double>& w) {
  t.assign(size_t(n), 0.0);
  w.assign(size_t(n), 0.0);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(constants::kPi * (i + 0.75) / (n + 0.5));
    // P_n' = n (x P_n - P_{n-1}) / (x^2 - 1)
    const auto slope = [n](double x_, const LegendrePair& q) {
      return n * (x_ * q.p - q.p_prev) / (x_ * x_ - 1.0);
    };
    for (int it = 0; it < 100; ++it) {  // Newton on P_n
      const LegendrePair q = legendre_pair(n, x);
      const double dx = q.p / slope(x, q);
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    const double dp = slope(x, legendre_pair(n, x));
    t[size_t(i)] = 0.5 * x;
    w[size_t(i)] = 1.0 / ((1.0 - x * x) * dp * dp);  // 2 / ((1 - x^2) P'^2), halved
  }
}

// Runtime ISA dispatch as for the direct kernel (aero/biot_savart.cpp): FMA and gathers
// where the CPU has them; not under ThreadSanitizer (the ifunc resolver runs before it).
#if defined(__SANITIZE_THREAD__)
#define TELLTALE_TREE_CLONES
#else
#define TELLTALE_TREE_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#endif

TELLTALE_TREE_CLONES void m2l_terms(const Tables& T, int q, const double* a, const double* M, double* L) {
  const int nc = T.count_p;
  const int nj = T.count[size_t(q)];
  for (int j = 0; j < nj; ++j) {
    const int nk = T.count[size_t(q - T.deg[size_t(j)])];
    const int* n = T.m2l_n.data() + T.m2l_off[size_t(j)];
    const double* c = T.m2l_c.data() + T.m2l_off[size_t(j)];
    const double *M0 = M, *M1 = M + nc, *M2 = M + 2 * nc;
    double s0 = 0.0, s1 = 0.0, s2 = 0.0;
#pragma omp simd reduction(+ : s0, s1, s2)
    for (int k = 0; k < nk; ++k) {
      const double f = c[k] * a[n[k]];
      s0 += f * M0[k];
      s1 += f * M1[k];
      s2 += f * M2[k];
    }
    L[j] += s0;
    L[nc + j] += s1;
    L[2 * nc + j] += s2;
  }
}

void curl_coefficients(const Tables& T, const double* L, double* W) {
  const int nc = T.count_p, nw = T.count[size_t(T.p - 1)];
  const double *L0 = L, *L1 = L + nc, *L2 = L + 2 * nc;
  for (int i = 0; i < nw; ++i) {
    const auto& e = T.e[size_t(i)];
    const auto& up = T.plus1[size_t(i)];  // degree <= p: inside L
    const double d0 = e[0] + 1.0, d1 = e[1] + 1.0, d2 = e[2] + 1.0;
    const auto u0 = size_t(up[0]), u1 = size_t(up[1]), u2 = size_t(up[2]);
    W[i] = d2 * L1[u2] - d1 * L2[u1];           // d_z Psi_y - d_y Psi_z
    W[nw + i] = d0 * L2[u0] - d2 * L0[u2];      // d_x Psi_z - d_z Psi_x
    W[2 * nw + i] = d1 * L0[u1] - d0 * L1[u0];  // d_y Psi_x - d_x Psi_y
  }
}

TELLTALE_TREE_CLONES Vec3 dot3(int n, const double* __restrict m, const double* __restrict W) {
  const double *W0 = W, *W1 = W + n, *W2 = W + 2 * n;
  double s0 = 0.0, s1 = 0.0, s2 = 0.0;
#pragma omp simd reduction(+ : s0, s1, s2)
  for (int i = 0; i < n; ++i) {
    s0 += W0[i] * m[i];
    s1 += W1[i] * m[i];
    s2 += W2[i] * m[i];
  }
  return {s0, s1, s2};
}

TELLTALE_TREE_CLONES void add_weighted(int nc, double weight, const double* __restrict mono,
                                       double* __restrict w) {
#pragma omp simd
  for (int c = 0; c < nc; ++c) w[c] += weight * mono[c];
}

TELLTALE_TREE_CLONES void add_moments(int nc, const Vec3& q, const double* __restrict w,
                                      double* __restrict M) {
  const double q0 = q(0), q1 = q(1), q2 = q(2);
  double* __restrict M0 = M, * __restrict M1 = M + nc, * __restrict M2 = M + 2 * nc;
#pragma omp simd
  for (int c = 0; c < nc; ++c) {
    M0[c] += q0 * w[c];
    M1[c] += q1 * w[c];
    M2[c] += q2 * w[c];
  }
}

}  // namespace telltale::aero::tree
