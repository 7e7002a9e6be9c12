// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/detail/wake.h"

#include <algorithm>
#include <cmath>

namespace telltale::aero {

RingGrid Wake::ring_grid(int first_row, int last_row) const {
  RingGrid g;
  g.nvi = last_row - first_row + 1;
  g.nvj = points_per_row;
  g.vertex.resize(static_cast<size_t>(g.nvi * g.nvj));
  for (int j = 0; j < g.nvj; ++j)
    for (int k = 0; k < g.nvi; ++k) g.vertex[size_t(j * g.nvi + k)] = rows[size_t(first_row + k)][size_t(j)];
  return g;
}

int Wake::row_age(int k) const {
  int age = 0;
  for (int r = 0; r < k; ++r) age += row_span(r);
  return age;
}

std::vector<double> Wake::segment_cores(const RingGrid& g, int first_row) const {
  std::vector<double> core(static_cast<size_t>(g.segment_count()));
  const int nstrip = g.nvj - 1;
  std::vector<double> age(static_cast<size_t>(g.nvi));  // of each point row (rows as shed)
  for (int k = 0, a = row_age(first_row); k < g.nvi; ++k) {
    age[size_t(k)] = point_row_age.empty() ? double(a) : point_row_age[size_t(first_row + k)];
    a += row_span(first_row + k);
  }
  for (int j = 0; j < g.nvj; ++j) {  // streamwise segments on strip edges
    const double c =
        std::min(strip_core_m[size_t(std::max(j - 1, 0))], strip_core_m[size_t(std::min(j, nstrip - 1))]);
    for (int k = 0; k < g.nvi - 1; ++k)
      core[size_t(g.chord_segment(k, j))] =
          c + core_growth_m_per_row * 0.5 * (age[size_t(k)] + age[size_t(k + 1)]);
  }
  for (int j = 0; j < nstrip; ++j)
    for (int k = 0; k < g.nvi; ++k) {
      const int row = first_row + k;
      core[size_t(g.span_segment(k, j))] =
          row == 0 ? shed_segment_core_m[size_t(j)]
                   : strip_core_m[size_t(j)] + core_growth_m_per_row * age[size_t(k)];
    }
  return core;
}

void Wake::segments(CoreModel model, SegmentSet& out, int first_ring_row) const {
  const int last = static_cast<int>(rows.size()) - 1;
  if (last - first_ring_row < 1) return;
  const RingGrid g = ring_grid(first_ring_row, last);
  std::vector<double> gamma(static_cast<size_t>(g.ring_count()));
  for (int j = 0; j < g.nvj - 1; ++j)
    for (int k = 0; k < g.nvi - 1; ++k)
      gamma[size_t(j * (g.nvi - 1) + k)] = strength[size_t(first_ring_row + k)][size_t(j)];
  append_segments(g, g.segment_strengths(gamma), segment_cores(g, first_ring_row), model, out);
}

std::vector<Vec3> Wake::flat_points() const {
  std::vector<Vec3> p;
  p.reserve(rows.size() * static_cast<size_t>(points_per_row));
  for (const auto& r : rows) p.insert(p.end(), r.begin(), r.end());
  return p;
}

Wake start_wake(const SurfaceLattice& sail, const std::vector<Vec3>& near_row) {
  Wake w;
  w.points_per_row = static_cast<int>(sail.shed_line.size());
  w.rows = {sail.shed_line, near_row};
  w.previous_velocity.resize(2);
  w.strength.assign(1, std::vector<double>(size_t(sail.panels_j), 0.0));
  set_wake_cores(sail, w);
  return w;
}

void set_wake_cores(const SurfaceLattice& sail, Wake& w) {
  w.strip_core_m = sail.shed_core_m;
  w.shed_segment_core_m.resize(size_t(sail.panels_j));
  for (int j = 0; j < sail.panels_j; ++j)
    w.shed_segment_core_m[size_t(j)] = sail.segment_core_m[size_t(sail.rings.span_segment(sail.panels_i, j))];
}

void SurfaceGuard::build(const std::vector<SurfaceLattice>& surfaces, bool mirror_plane,
                         double standoff_fraction) {
  panels.clear();
  mirror = mirror_plane;
  for (const SurfaceLattice& s : surfaces) {
    const int ni = s.panels_i + 1;
    for (int j = 0; j < s.panels_j; ++j) {
      for (int i = 0; i < s.panels_i; ++i) {
        const size_t p = static_cast<size_t>(j * s.panels_i + i);
        Panel q;
        q.c = s.panel_centre[p];
        q.n = s.normal[p];
        q.v[0] = s.grid_vertex[size_t(j * ni + i)];
        q.v[1] = s.grid_vertex[size_t(j * ni + i + 1)];
        q.v[2] = s.grid_vertex[size_t((j + 1) * ni + i + 1)];
        q.v[3] = s.grid_vertex[size_t((j + 1) * ni + i)];
        q.radius2 = 0.0;
        for (const Vec3& v : q.v) q.radius2 = std::max(q.radius2, (v - q.c).squaredNorm());
        q.standoff = standoff_fraction * s.panel_size_m[p];
        panels.push_back(q);
      }
    }
  }
  group_panels();
}

void SurfaceGuard::group_panels() {
  groups.clear();
  for (int first = 0; first < int(panels.size()); first += kGuardGroupPanels) {
    Group g;
    g.first = first;
    g.count = std::min(kGuardGroupPanels, int(panels.size()) - first);
    g.c = Vec3::Zero();
    for (int k = first; k < first + g.count; ++k) g.c += panels[size_t(k)].c / double(g.count);
    for (int k = first; k < first + g.count; ++k) {
      const Panel& q = panels[size_t(k)];
      g.radius = std::max(g.radius, (q.c - g.c).norm() + std::sqrt(q.radius2));
    }
    groups.push_back(g);
  }
}

bool SurfaceGuard::keep_outside(const Vec3& from, Vec3& to) const {
  bool moved = false;
  const Vec3 d = to - from;
  const double reach2 = d.squaredNorm(), reach = std::sqrt(reach2);
  for (const Group& g : groups) {
    // |from - c_q| >= |from - C| - |c_q - C| > r_q + reach (a margin for the round-off)
    const double R = (g.radius + reach) * (1.0 + 1e-12);
    if ((from - g.c).squaredNorm() > R * R) continue;
    for (int k = g.first; k < g.first + g.count; ++k)
      moved = keep_off_panel(panels[size_t(k)], from, d, reach2, to) || moved;
  }
  if (mirror && to.z() < 0.0) {  // the water plane: reflect back above it
    to.z() = -to.z();
    moved = true;
  }
  return moved;
}

bool SurfaceGuard::keep_off_panel(const Panel& q, const Vec3& from, const Vec3& d, double reach2, Vec3& to) {
  {
    // Both ends far from the panel's bounding sphere: no crossing possible.
    const double r = std::sqrt(q.radius2) + std::sqrt(reach2);
    if ((from - q.c).squaredNorm() > r * r) return false;
    const double d0 = q.n.dot(from - q.c), d1 = q.n.dot(to - q.c);
    if (!(d0 * d1 < 0.0)) return false;                            // no change of side of the panel plane
    if (std::abs(d0) < 1e-9 * std::sqrt(q.radius2)) return false;  // starts on it: the shed line
    const double t = d0 / (d0 - d1);
    const Vec3 x = from + t * d;
    bool inside = true;
    for (int e = 0; e < 4 && inside; ++e)
      inside = (q.v[(e + 1) % 4] - q.v[e]).cross(x - q.v[e]).dot(q.n) >= 0.0;
    if (!inside) return false;
    // Back to the side it came from, at the standoff distance from the plane.
    to += (std::copysign(q.standoff, d0) - d1) * q.n;
    return true;
  }
}

int advance_wake(Wake& w, const std::vector<Vec3>& velocity, double dt, const std::vector<Vec3>& near_row,
                 int max_ring_rows, const SurfaceGuard& guard, int merge_after_rows) {
  int moved = 0;
  size_t flat = w.rows.front().size();  // row 0 (the shed line) stays on the leech
  for (size_t k = 1; k < w.rows.size(); ++k) {
    auto& row = w.rows[k];
    auto& prev = w.previous_velocity[k];
    const bool ab2 = !prev.empty();
    std::vector<Vec3> now(row.size());
    for (size_t j = 0; j < row.size(); ++j, ++flat) {
      now[j] = velocity[flat];
      // Adams-Bashforth 2: x += dt (3/2 v_n - 1/2 v_{n-1}); Euler on a point's first move.
      const Vec3 step = ab2 ? Vec3(dt * (1.5 * now[j] - 0.5 * prev[j])) : Vec3(dt * now[j]);
      Vec3 to = row[j] + step;
      if (guard.keep_outside(row[j], to)) ++moved;
      row[j] = to;
    }
    prev = std::move(now);
  }
  if (w.span.size() != w.strength.size()) w.span.assign(w.strength.size(), 1);
  w.rows.insert(w.rows.begin() + 1, near_row);
  w.previous_velocity.insert(w.previous_velocity.begin() + 1, std::vector<Vec3>());
  w.strength.insert(w.strength.begin(), w.strength.front());  // next solve overwrites row 0
  w.span.insert(w.span.begin(), 1);
  merge_far_rows(w, merge_after_rows);
  // Far-wake truncation by age (steps shed), so that a merged wake reaches as far as an
  // unmerged one of max_ring_rows rows.
  while (w.ring_rows() > 1 && w.row_age(w.ring_rows() - 1) >= max_ring_rows) {
    w.rows.pop_back();
    w.previous_velocity.pop_back();
    w.strength.pop_back();
    w.span.pop_back();
  }
  return moved;
}

int merge_far_rows(Wake& w, int merge_after_rows) {
  if (merge_after_rows <= 0) return 0;
  if (w.span.size() != w.strength.size()) w.span.assign(w.strength.size(), 1);
  int merges = 0;
  for (int before = -1; before != merges;) {  // to the fixed point (one merge a step in a run)
    before = merges;
    int age = w.row_span(0);  // ring row 0 (the matrix's near-wake row) is never merged
    for (int r = 1; r + 1 < w.ring_rows();) {
      const int s = w.span[size_t(r)];
      if (w.span[size_t(r + 1)] != s || age < merge_after_rows * s) {
        age += s;
        ++r;
        continue;
      }
      const auto &p0 = w.rows[size_t(r)], &p1 = w.rows[size_t(r + 1)], &p2 = w.rows[size_t(r + 2)];
      auto& g = w.strength[size_t(r)];
      const auto& g1 = w.strength[size_t(r + 1)];
      for (size_t j = 0; j < g.size(); ++j) {  // lengths along the strip's middle
        const Vec3 m0 = 0.5 * (p0[j] + p0[j + 1]), m1 = 0.5 * (p1[j] + p1[j + 1]),
                   m2 = 0.5 * (p2[j] + p2[j + 1]);
        const double la = (m1 - m0).norm(), lb = (m2 - m1).norm();
        g[j] = la + lb > 0.0 ? (la * g[j] + lb * g1[j]) / (la + lb) : 0.5 * (g[j] + g1[j]);
      }
      w.strength.erase(w.strength.begin() + r + 1);
      w.rows.erase(w.rows.begin() + r + 1);
      w.previous_velocity.erase(w.previous_velocity.begin() + r + 1);
      w.span[size_t(r)] = 2 * s;
      w.span.erase(w.span.begin() + r + 1);
      ++merges;  // r stays: the merged row may merge with the next one
    }
  }
  return merges;
}

}  // namespace telltale::aero
