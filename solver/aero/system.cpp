// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/detail/system.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/huge_pages.h"
#include "core/run.h"

namespace telltale::aero {

SystemLayout make_layout(const std::vector<SurfaceLattice>& surfaces) {
  SystemLayout L;
  for (size_t s = 0; s < surfaces.size(); ++s) {
    const int n = surfaces[s].panels_i * surfaces[s].panels_j;
    L.blocks.push_back({SystemLayout::BlockKind::kSurfaceRings, static_cast<int>(s), L.unknowns, n});
    L.unknowns += n;
  }
  return L;
}

namespace {

/// Unit-strength segments of every sail (+ images); first index of each sail's segments.
SegmentSet unit_segments(const std::vector<SurfaceLattice>& surfaces, const std::vector<Wake>& wakes,
                         const Options& opt, std::vector<int>& first, std::vector<int>& first_near,
                         std::vector<RingGrid>& near) {
  SegmentSet U;
  for (size_t s = 0; s < surfaces.size(); ++s) {
    const SurfaceLattice& L = surfaces[s];
    first.push_back(U.size());
    append_segments(L.rings, std::vector<double>(size_t(L.rings.segment_count()), 1.0), L.segment_core_m,
                    opt.core_model, U);
    near.push_back(wakes[s].ring_grid(0, wakes[s].matrix_rows));
    first_near.push_back(U.size());
    append_segments(near.back(), std::vector<double>(size_t(near.back().segment_count()), 1.0),
                    wakes[s].segment_cores(near.back(), 0), opt.core_model, U);
  }
  return U;
}

/// A ring's four unique segments as indices into the row of segment influences (ring_segments:
/// the first two along, the last two against the ring's sense).
using RingStencil = std::array<int, 4>;

RingStencil ring_stencil(const RingGrid& g, int r, int first) {
  int seg[4];
  double sign[4];
  g.ring_segments(r, seg, sign);
  return {first + seg[0], first + seg[1], first + seg[2], first + seg[3]};
}

/// As ring_segments' signed sum, sign[k] * s[seg[k]] left to right (+, +, -, -): bit for bit.
double ring_sum(const RingStencil& r, const double* s) {
  return s[r[0]] + s[r[1]] - s[r[2]] - s[r[3]];
}

/// The columns of the matrix as stencils into the row of segment influences: each sail ring's,
/// and for the trailing-edge column of each strip its near-wake rings' (added in ring order).
struct ColumnStencils {
  std::vector<RingStencil> ring;               ///< per column (unknown)
  std::vector<std::vector<RingStencil>> wake;  ///< per column: the near-wake rings it carries
};

ColumnStencils column_stencils(const SystemLayout& layout, const std::vector<SurfaceLattice>& surfaces,
                               const std::vector<int>& first, const std::vector<int>& first_near,
                               const std::vector<RingGrid>& near) {
  ColumnStencils c;
  c.ring.resize(size_t(layout.unknowns));
  c.wake.resize(size_t(layout.unknowns));
  for (const auto& b : layout.blocks) {
    const auto s = size_t(b.component);
    const SurfaceLattice& C = surfaces[s];
    for (int r = 0; r < b.size; ++r) c.ring[size_t(b.offset + r)] = ring_stencil(C.rings, r, first[s]);
    const int mr = near[s].nvi - 1;  // matrix rows of the wake (1 in time stepping)
    for (int j = 0; j < C.panels_j; ++j)
      for (int k = 0; k < mr; ++k)
        c.wake[size_t(b.offset + j * C.panels_i + C.panels_i - 1)].push_back(
            ring_stencil(near[s], j * mr + k, first_near[s]));
  }
  return c;
}

/// Rows evaluated together: their entries of a column are written as one contiguous run of
/// the column-major matrix (a row at a time wrote one entry per column, n^2 strided stores).
constexpr int kAssemblyRowBlock = 8;

}  // namespace

Eigen::MatrixXd assemble_matrix(const SystemLayout& layout, const std::vector<SurfaceLattice>& surfaces,
                                const std::vector<Wake>& wakes, const Options& opt) {
  std::vector<int> first, first_near;
  std::vector<RingGrid> near;
  SegmentSet U = unit_segments(surfaces, wakes, opt, first, first_near, near);
  const int nseg = U.size();
  if (opt.mirror) U.append_mirror_images(nseg);
  const int n = layout.unknowns;
  const ColumnStencils cols = column_stencils(layout, surfaces, first, first_near, near);
  Eigen::MatrixXd A = huge_page_matrix(n, n);
  // Rows: the Neumann condition of each sail block (all rows are sail rows today).
  std::vector<std::pair<int, int>> rows;  // (sail, panel)
  for (const auto& b : layout.blocks)
    for (int p = 0; p < b.size; ++p) rows.emplace_back(b.component, p);
  const int nt = team_size(opt.threads);
  const int row_blocks = (n + kAssemblyRowBlock - 1) / kAssemblyRowBlock;
  const auto width = static_cast<size_t>(U.size());
  const CancellationToken* stop = active_cancel_token();  // the team does not share the thread_local
#pragma omp parallel num_threads(nt) if (nt > 1)
  {
    std::vector<double> buf(width * kAssemblyRowBlock);
#pragma omp for schedule(static)
    for (int rb = 0; rb < row_blocks; ++rb) {
      if (stop != nullptr && stop->cancel_requested()) continue;  // the matrix is dropped below
      const int r0 = rb * kAssemblyRowBlock, nr = std::min(kAssemblyRowBlock, n - r0);
      for (int q = 0; q < nr; ++q) {
        const auto [s, p] = rows[size_t(r0 + q)];
        const SurfaceLattice& L = surfaces[size_t(s)];
        double* row = buf.data() + size_t(q) * width;
        normal_influence_row(U, opt.core_model, L.collocation[size_t(p)], L.normal[size_t(p)], row);
        if (opt.mirror)
          for (int k = 0; k < nseg; ++k) row[k] += row[k + nseg];
      }
      for (int col = 0; col < n; ++col) {  // columns: ring strengths of each sail block
        double* out = &A(r0, col);
        for (int q = 0; q < nr; ++q) {
          const double* row = buf.data() + size_t(q) * width;
          double v = ring_sum(cols.ring[size_t(col)], row);
          for (const RingStencil& w : cols.wake[size_t(col)])
            v += ring_sum(w, row);  // near wake: TE strength
          out[q] = v;
        }
      }
    }
  }
  throw_if_cancelled("aero influence-matrix assembly");
  return A;
}

SegmentSet bound_segments(const SystemLayout& layout, const std::vector<SurfaceLattice>& surfaces,
                          const Eigen::VectorXd& gamma, const Options& opt, double core_fraction) {
  SegmentSet B;
  for (const auto& b : layout.blocks) {
    const SurfaceLattice& L = surfaces[size_t(b.component)];
    const std::vector<double> g(gamma.data() + b.offset, gamma.data() + b.offset + b.size);
    std::vector<double> core = L.segment_core_m;
    if (core_fraction >= 0.0)
      for (size_t k = 0; k < core.size(); ++k) core[k] = core_fraction * L.segment_size_m[k];
    append_segments(L.rings, L.rings.segment_strengths(g), core, opt.core_model, B);
  }
  if (opt.mirror) B.append_mirror_images(B.size());
  return B;
}

SegmentSet wake_segments(const std::vector<Wake>& wakes, const Options& opt, int first_ring_row) {
  SegmentSet W;
  for (const Wake& w : wakes) w.segments(opt.core_model, W, first_ring_row);
  if (opt.mirror) W.append_mirror_images(W.size());
  return W;
}

void add_source_velocity(const std::vector<SurfaceLattice>& surfaces,
                         const std::vector<std::vector<double>>& zeta, const Options& opt,
                         const std::vector<Vec3>& points, std::vector<Vec3>& velocity) {
  std::vector<Vec3> c;
  std::vector<double> strength, core2;
  for (size_t s = 0; s < surfaces.size(); ++s) {
    const auto& z = zeta[s];
    if (std::none_of(z.begin(), z.end(), [](double v) { return v != 0.0; })) continue;
    for (size_t p = 0; p < z.size(); ++p) {
      const double core = surfaces[s].panel_size_m[p];
      c.push_back(surfaces[s].panel_centre[p]);
      strength.push_back(z[p] * surfaces[s].panel_area_m2[p]);
      core2.push_back(core * core);
      if (opt.mirror) {  // image source: same sign
        c.push_back(Vec3(c.back().x(), c.back().y(), -c.back().z()));
        strength.push_back(strength.back());
        core2.push_back(core2.back());
      }
    }
  }
  if (c.empty()) return;
  const int np = static_cast<int>(points.size());
#pragma omp parallel for schedule(static) num_threads(team_size(opt.threads))
  for (int i = 0; i < np; ++i) {
    Vec3 v = Vec3::Zero();
    for (size_t k = 0; k < c.size(); ++k) {
      const Vec3 r = points[size_t(i)] - c[k];
      const double d2 = r.squaredNorm() + core2[k];
      v += strength[k] * r / (d2 * std::sqrt(d2));
    }
    velocity[size_t(i)] += v;
  }
}

}  // namespace telltale::aero
