// SPDX-License-Identifier: GPL-3.0-or-later
// The vortex-ring lattice of a sail and the ring grids of the wakes (docs/theory.md §3).
#pragma once
#include <vector>

#include "aero/detail/biot_savart.h"
#include "aero/options.h"
#include "core/types.h"

namespace telltale::aero {

/// Chordwise placement of ring edges and collocation points along one grid line of
/// n + 1 points (n panels): the same rule in the 3-D lattice and the 2-D strip mode.
struct LayoutRule {
  /// Ring edge e (0..n) as p_e + edge_fraction * (p_{e+1} - p_e); the last edge
  /// extrapolates past p_n by edge_fraction of the last panel.
  double edge_fraction = 0.25;
  /// Collocation at this fraction of each panel (chordwise).
  double collocation_fraction = 0.75;
};
LayoutRule layout_rule(LatticeLayout layout);

/// Point and tangent (d/ds) at the continuous index s (0..n, extrapolated beyond) of a
/// polyline of n + 1 points, by the quadratic through the three nearest points (the
/// panel's own two and the next, or the previous at the last panel). Second order, so
/// that the collocation point and normal follow the camber line, not the panel chord:
/// sampling the slope on the chord of a curved panel is the same quarter-panel error as
/// the unshifted layout (docs/theory.md §3).
Vec3 line_point(const std::vector<Vec3>& line, double s);
Vec3 line_tangent(const std::vector<Vec3>& line, double s);

/// Ring edge points along a chordwise line of n + 1 points (n + 1 edges): at s = e +
/// edge_fraction, the last one edge_fraction of a panel past the end.
std::vector<Vec3> ring_edges(const std::vector<Vec3>& line, const LayoutRule& rule);

/// A grid of vertices (nvi x nvj, i-fastest) carrying (nvi-1) x (nvj-1) vortex rings.
/// Ring (i, j) circulates V(i,j) -> V(i+1,j) -> V(i+1,j+1) -> V(i,j+1), right-handed
/// about (dV/di x dV/dj). Unique segments: "chord" (i,j): V(i,j) -> V(i+1,j),
/// index j*(nvi-1)+i; then "span" (i,j): V(i,j) -> V(i,j+1), index chord_count + j*nvi+i.
struct RingGrid {
  int nvi = 0;
  int nvj = 0;
  std::vector<Vec3> vertex;

  const Vec3& at(int i, int j) const { return vertex[static_cast<size_t>(j * nvi + i)]; }
  int ring_count() const { return (nvi - 1) * (nvj - 1); }
  int chord_segment_count() const { return (nvi - 1) * nvj; }
  int segment_count() const { return chord_segment_count() + nvi * (nvj - 1); }
  int chord_segment(int i, int j) const { return j * (nvi - 1) + i; }
  int span_segment(int i, int j) const { return chord_segment_count() + j * nvi + i; }
  /// The four unique segments of ring r and their signs (+1 along, -1 against).
  void ring_segments(int r, int seg[4], double sign[4]) const;
  /// Net circulation of every unique segment for ring strengths `gamma` (ring_count).
  std::vector<double> segment_strengths(const std::vector<double>& gamma) const;
  /// Segment end points.
  void segment_ends(int s, Vec3& a, Vec3& b) const;
};

/// Appends every unique segment of `grid` with strengths `segment_gamma` and per-segment
/// core radii to `out`.
void append_segments(const RingGrid& grid, const std::vector<double>& segment_gamma,
                     const std::vector<double>& segment_core_m, CoreModel model, SegmentSet& out);

/// The lattice of one sail built from its grid.
struct SurfaceLattice {
  int panels_i = 0, panels_j = 0;
  RingGrid rings;                      ///< (panels_i+1) x (panels_j+1) ring vertices
  std::vector<Vec3> collocation;       ///< per panel
  std::vector<Vec3> normal;            ///< per panel, unit, to windward
  std::vector<Vec3> panel_centre;      ///< bilinear centre of the grid panel
  std::vector<double> panel_area_m2;   ///< grid panel area
  std::vector<double> ring_area_m2;    ///< ring (doublet panel) area
  std::vector<double> panel_size_m;    ///< smaller of the mean chordwise and spanwise sides
  std::vector<double> segment_size_m;  ///< smallest neighbouring panel size of every unique segment
  std::vector<double> segment_core_m;  ///< bound core radius: bound_core_fraction x segment_size_m
  std::vector<Vec3> shed_line;         ///< nj points: the last ring edge (where the wake starts)
  std::vector<double> shed_core_m;     ///< wake core radius per strip (panels_j)
  std::vector<Vec3> grid_vertex;       ///< the sail grid (for non-penetration)
  double area_m2 = 0.0;
};

/// Sail-plan (planform) area: the ruled surface of the straight chords from luff (i = 0)
/// to leech at every grid line, the area of the sail measured flat by its chord widths
/// (ReferenceArea::kPlanform).
double planform_area_m2(const SurfaceLattice& L);

/// Throws ValidationError for a degenerate grid (fewer than 2 x 2 vertices, non-finite
/// points, zero-area panels); `name` prefixes the messages.
SurfaceLattice build_lattice(const StructuredGrid& grid, const Options& options, const std::string& name);

}  // namespace telltale::aero
