// SPDX-License-Identifier: GPL-3.0-or-later
#include "structure/detail/fibre_mapping.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/constants.h"

namespace telltale::structure {
namespace {

using constants::kPi;

struct Cell {
  Vec3 p1, p2, p3, p4;  // (i,j), (i+1,j), (i+1,j+1), (i,j+1)
  Vec3 at(double s, double r) const {
    return (1 - s) * (1 - r) * p1 + s * (1 - r) * p2 + s * r * p3 + (1 - s) * r * p4;
  }
};

Cell cell_of(const StructuredGrid& g, int i, int j) {
  return {g.at(i, j), g.at(i + 1, j), g.at(i + 1, j + 1), g.at(i, j + 1)};
}

int interval_of(const std::vector<double>& knots, double x) {
  const auto it = std::upper_bound(knots.begin(), knots.end(), x);
  const int k = static_cast<int>(it - knots.begin()) - 1;
  return std::clamp(k, 0, static_cast<int>(knots.size()) - 2);
}

double wrap_pi(double a) {  // line direction angle into [0, pi)
  a = std::fmod(a, kPi);
  return a < 0 ? a + kPi : a;
}

// Splits one fibre piece (3-D vector d in cell (i,j), mid-point local coords s,r) among the
// cell's cords by orientation and position; returns the strength-length given.
double distribute_piece(const StructuredGrid& g, int i, int j, double s, double r, const Vec3& d, double ae_N,
                        std::vector<Cord>& cords) {
  const double ell = d.norm();
  if (ell <= 0.0) return 0.0;
  const Cell c = cell_of(g, i, j);
  const std::array<Vec3, 4> dirs = {0.5 * (c.p2 - c.p1 + c.p3 - c.p4), 0.5 * (c.p4 - c.p1 + c.p3 - c.p2),
                                    c.p3 - c.p1, c.p4 - c.p2};
  const Vec3 e1 = dirs[0].normalized();
  const Vec3 n = dirs[0].cross(dirs[1]).normalized();
  const Vec3 e2 = n.cross(e1);
  auto angle = [&](const Vec3& v) { return wrap_pi(std::atan2(v.dot(e2), v.dot(e1))); };
  // Cord directions sorted by angle; the fibre lies between two cyclically adjacent ones.
  std::array<std::pair<double, int>, 4> ang;
  for (int k = 0; k < 4; ++k) ang[static_cast<size_t>(k)] = {angle(dirs[static_cast<size_t>(k)]), k};
  std::sort(ang.begin(), ang.end());
  const double th = angle(d);
  std::array<double, 4> w{};
  for (int k = 0; k < 4; ++k) {
    const double a0 = ang[static_cast<size_t>(k)].first;
    double a1 = ang[static_cast<size_t>((k + 1) % 4)].first;
    if (k == 3) a1 += kPi;
    double t = th;
    if (t < a0) t += kPi;
    if (t >= a0 && t <= a1) {
      const double f = a1 > a0 ? (t - a0) / (a1 - a0) : 0.0;
      w[static_cast<size_t>(ang[static_cast<size_t>(k)].second)] += 1.0 - f;
      w[static_cast<size_t>(ang[static_cast<size_t>((k + 1) % 4)].second)] += f;
      break;
    }
  }
  const CordNumbering num(g.ni, g.nj);
  const std::array<std::pair<int, double>, 6> share = {{{num.u_cord(i, j), w[0] * (1 - r)},
                                                        {num.u_cord(i, j + 1), w[0] * r},
                                                        {num.v_cord(i, j), w[1] * (1 - s)},
                                                        {num.v_cord(i + 1, j), w[1] * s},
                                                        {num.diag_plus(i, j), w[2]},
                                                        {num.diag_minus(i, j), w[3]}}};
  double given = 0.0;
  for (const auto& [idx, wt] : share) {
    auto& cord = cords[static_cast<size_t>(idx)];
    if (wt <= 0.0 || cord.rest_length_m <= 0.0) continue;
    cord.strength_N += ae_N * ell * wt / cord.rest_length_m;
    given += ae_N * ell * wt;
  }
  return given;
}

// Local cell coordinates of a (u,v) point in cell (i,j).
Vec2 local_coords(const GridParameters& mp, int i, int j, const Vec2& uv) {
  return {(uv.x() - mp.u[static_cast<size_t>(i)]) /
              (mp.u[static_cast<size_t>(i + 1)] - mp.u[static_cast<size_t>(i)]),
          (uv.y() - mp.v[static_cast<size_t>(j)]) /
              (mp.v[static_cast<size_t>(j + 1)] - mp.v[static_cast<size_t>(j)])};
}

Vec3 mould_point(const StructuredGrid& mould, const GridParameters& mp, const Vec2& uv, int i, int j) {
  const Vec2 sr = local_coords(mp, i, j, uv);
  return cell_of(mould, i, j).at(sr.x(), sr.y());
}

// One straight (u,v) segment: cut at every grid line it crosses, distribute each piece.
std::pair<double, double> map_segment(const StructuredGrid& mould, const GridParameters& mp, const Vec2& a,
                                      const Vec2& b, double ae_N, std::vector<Cord>& cords) {
  std::vector<double> ts = {0.0, 1.0};
  auto cuts = [&](const std::vector<double>& knots, double x0, double x1) {
    if (x0 == x1) return;
    for (double k : knots) {
      const double t = (k - x0) / (x1 - x0);
      if (t > 0.0 && t < 1.0) ts.push_back(t);
    }
  };
  cuts(mp.u, a.x(), b.x());
  cuts(mp.v, a.y(), b.y());
  std::sort(ts.begin(), ts.end());
  double fibre_len = 0.0, given = 0.0;
  for (size_t k = 0; k + 1 < ts.size(); ++k) {
    if (ts[k + 1] - ts[k] < 1e-12) continue;
    const Vec2 q0 = a + ts[k] * (b - a), q1 = a + ts[k + 1] * (b - a), qm = 0.5 * (q0 + q1);
    const int i = interval_of(mp.u, qm.x()), j = interval_of(mp.v, qm.y());
    const Vec3 d = mould_point(mould, mp, q1, i, j) - mould_point(mould, mp, q0, i, j);
    const Vec2 sr = local_coords(mp, i, j, qm);
    fibre_len += d.norm();
    given += distribute_piece(mould, i, j, sr.x(), sr.y(), d, ae_N, cords);
  }
  return {ae_N * fibre_len, given};
}

bool fibre_to_uv(const StructuredGrid& mould, const GridParameters& mp, const Fibre& f, size_t index,
                 std::vector<Vec2>& uv, Validator& problems) {
  const double tol = 1e-9;
  const StructuredGrid& g = mould;
  const double size = (g.points_gff_m.front() - g.points_gff_m.back()).norm();
  if (!f.points_uv.empty()) {
    uv = f.points_uv;
  } else {
    uv.clear();
    for (size_t k = 0; k < f.points_gff_m.size(); ++k) {
      Vec2 q;
      const double dist = project_to_mould(mould, mp, f.points_gff_m[k], q);
      // A point further from the mould than 1% of its size is not "on the sail".
      if (!(dist <= 0.01 * size)) {
        std::ostringstream os;
        os << "fibres[" << index << "].points_gff_m[" << k << "] is " << dist
           << " m from the mould, violated constraint: distance <= " << 0.01 * size
           << " m (fibre off the sail)";
        problems.require(false, os.str());
        return false;
      }
      uv.push_back(q);
    }
  }
  for (size_t k = 0; k < uv.size(); ++k) {
    const Vec2& q = uv[k];
    if (!(q.x() >= -tol && q.x() <= 1 + tol && q.y() >= -tol && q.y() <= 1 + tol)) {
      std::ostringstream os;
      os << "fibres[" << index << "].points_uv[" << k << "] = (" << q.x() << ", " << q.y()
         << "), violated constraint: 0 <= u, v <= 1 (fibre off the sail)";
      problems.require(false, os.str());
      return false;
    }
  }
  return true;
}

}  // namespace

double project_to_mould(const StructuredGrid& mould, const GridParameters& mp, const Vec3& p, Vec2& uv) {
  const StructuredGrid& g = mould;
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j + 1 < g.nj; ++j) {
    for (int i = 0; i + 1 < g.ni; ++i) {
      const Cell c = cell_of(g, i, j);
      double s = 0.5, r = 0.5;
      for (int it = 0; it < 8; ++it) {  // Gauss-Newton on the bilinear patch, clamped
        const Vec3 xs = (1 - r) * (c.p2 - c.p1) + r * (c.p3 - c.p4);
        const Vec3 xr = (1 - s) * (c.p4 - c.p1) + s * (c.p3 - c.p2);
        const Vec3 res = c.at(s, r) - p;
        Eigen::Matrix2d jtj;
        jtj << xs.dot(xs), xs.dot(xr), xs.dot(xr), xr.dot(xr);
        const Vec2 step = jtj.ldlt().solve(Vec2(-xs.dot(res), -xr.dot(res)));
        if (!step.allFinite()) break;
        s = std::clamp(s + step.x(), 0.0, 1.0);
        r = std::clamp(r + step.y(), 0.0, 1.0);
      }
      const double d = (c.at(s, r) - p).norm();
      if (d < best) {
        best = d;
        uv = {mp.u[static_cast<size_t>(i)] +
                  s * (mp.u[static_cast<size_t>(i + 1)] - mp.u[static_cast<size_t>(i)]),
              mp.v[static_cast<size_t>(j)] +
                  r * (mp.v[static_cast<size_t>(j + 1)] - mp.v[static_cast<size_t>(j)])};
      }
    }
  }
  return best;
}

FibreMappingTotals map_fibres(const StructuredGrid& mould, const GridParameters& mp,
                              const std::vector<Fibre>& fibres, std::vector<Cord>& cords,
                              Validator& problems) {
  FibreMappingTotals tot;
  for (size_t f = 0; f < fibres.size(); ++f) {
    const Fibre& fib = fibres[f];
    const std::string name = "fibres[" + std::to_string(f) + "]";
    problems.positive(name + ".strength_N", fib.strength_N, " N");
    const size_t npts = fib.points_uv.empty() ? fib.points_gff_m.size() : fib.points_uv.size();
    problems.require(npts >= 2,
                     name + " has " + std::to_string(npts) + " points, violated constraint: points >= 2");
    if (!(fib.strength_N > 0.0) || npts < 2) continue;
    std::vector<Vec2> uv;
    if (!fibre_to_uv(mould, mp, fib, f, uv, problems)) continue;
    for (size_t k = 0; k + 1 < uv.size(); ++k) {
      const Vec2 a = uv[k].cwiseMax(0.0).cwiseMin(1.0), b = uv[k + 1].cwiseMax(0.0).cwiseMin(1.0);
      const auto [fl, given] = map_segment(mould, mp, a, b, fib.strength_N, cords);
      tot.fibre_strength_length_Nm += fl;
      tot.cord_strength_length_Nm += given;
    }
  }
  return tot;
}

}  // namespace telltale::structure
