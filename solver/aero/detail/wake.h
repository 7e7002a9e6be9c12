// SPDX-License-Identifier: GPL-3.0-or-later
// Free vortex wakes: shedding with the unsteady Kutta condition (paper eq. 2), force-free
// convection (2nd-order Adams-Bashforth), non-penetration of the surfaces, truncation.
#pragma once
#include <vector>

#include "aero/detail/lattice.h"
#include "core/types.h"

namespace telltale::aero {

/// The wake of one sail: point rows (row 0 on the shed line) and ring rows between them.
/// Row 1 is the prescribed near-wake row (shed line + V_A dt): ring row 0 between them
/// carries the CURRENT trailing-edge strength and is part of the influence matrix
/// (implicit unsteady Kutta condition, Katz & Plotkin §13.8), so that the vorticity shed
/// in a step sits one V dt downstream, not on the trailing edge. Rows 2.. are free.
struct Wake {
  int points_per_row = 0;
  std::vector<std::vector<Vec3>> rows;               ///< rows[k][j]
  std::vector<std::vector<Vec3>> previous_velocity;  ///< per point, for AB2; empty row = none
  std::vector<std::vector<double>> strength;         ///< strength[k][j]: ring between rows k, k+1
  std::vector<double> strip_core_m;                  ///< core per spanwise strip
  /// Core of the row-0 spanwise segments: that of the sail's trailing-edge segment they
  /// coincide with, so that the two cancel exactly in steady flow (a mismatched core
  /// leaves a spurious vortex of strength ~Gamma_TE half a panel from the last
  /// collocation point: -10% lift at wake core 0.25 on an AR-40 wing).
  std::vector<double> shed_segment_core_m;
  /// Core growth per point row downstream [m / row]: the far wake's cores widen with age
  /// (a diffusing vortex), so a rolled-up far wake stays regular.
  double core_growth_m_per_row = 0.0;
  /// Ring rows tied to the trailing-edge strength of their strip and so part of the
  /// influence matrix: 1 in time stepping (the near-wake row), every row of the fixed
  /// wake in the steady mode.
  int matrix_rows = 1;

  /// Steps of shed vorticity each ring row holds: 1 for a row as shed, 2^m after m far-wake
  /// merges (advance_wake). Empty or short: 1 for the rows it does not cover.
  std::vector<int> span;
  /// Ages of the point rows in rows of V_R dt where the wake was not shed step by step (the
  /// steady mode's fixed wake: its distances from the shed line / V_R dt), so that its cores
  /// grow with distance as a shed wake's do. Empty: row_age().
  std::vector<double> point_row_age;

  int ring_rows() const { return static_cast<int>(strength.size()); }
  int row_span(int r) const { return size_t(r) < span.size() ? span[size_t(r)] : 1; }
  /// Age of point row k in steps (the ring rows' spans before it): its distance downstream
  /// in rows as shed, which sets its core growth.
  int row_age(int k) const;
  /// Point rows [first_row, last_row] as a ring grid (i = row, j = spanwise).
  RingGrid ring_grid(int first_row, int last_row) const;
  /// Core of every segment of ring_grid(first_row, ...).
  std::vector<double> segment_cores(const RingGrid& g, int first_row) const;
  /// Segments of the ring rows from first_ring_row on, with their strengths.
  void segments(CoreModel model, SegmentSet& out, int first_ring_row = 0) const;
  /// All points flattened row-major (for velocity evaluation).
  std::vector<Vec3> flat_points() const;
};

/// A wake at the impulsive start: the shed line and the near-wake row, strength 0.
Wake start_wake(const SurfaceLattice& sail, const std::vector<Vec3>& near_row);
/// The cores the wake takes from its sail (after a geometry change too).
void set_wake_cores(const SurfaceLattice& sail, Wake& wake);

/// Surfaces the wake points must stay out of (the sail grids).
struct SurfaceGuard {
  struct Panel {
    Vec3 c, n;        ///< centre, unit normal
    Vec3 v[4];        ///< corners, counter-clockwise about n
    double radius2;   ///< squared bounding radius about c
    double standoff;  ///< distance to put a crossing point back at [m]
  };
  /// Consecutive panels [first, first + count) inside one sphere (centre, radius taking in
  /// every member's bounding sphere): a point whose path cannot reach the sphere cannot reach
  /// any of them, so keep_outside skips the group, the same panels visited in the same order.
  struct Group {
    Vec3 c;
    double radius = 0.0;
    int first = 0, count = 0;
  };
  std::vector<Panel> panels;
  std::vector<Group> groups;
  bool mirror = false;

  void build(const std::vector<SurfaceLattice>& surfaces, bool mirror_plane, double standoff_fraction);
  /// Moves `to` back to the side of `from` if the path from -> to crossed a panel, and
  /// above Z = 0 with the mirror. Returns true if the point was moved.
  bool keep_outside(const Vec3& from, Vec3& to) const;

 private:
  /// Panels per group: a sail's chordwise strip or less (on the AR-8 wing's 2,560 panels
  /// the guard was 22 % of a time step's CPU, a test of every panel for every wake point).
  static constexpr int kGuardGroupPanels = 16;
  void group_panels();
  static bool keep_off_panel(const Panel& q, const Vec3& from, const Vec3& d, double reach2, Vec3& to);
};

/// One time step of a wake: convect rows 1.. by dt with `velocity` (flat, as
/// flat_points()), AB2 where the previous velocity is known; row 1 thereby becomes a
/// free row carrying the strength just solved (the shed doublet keeps its leech value,
/// paper eq. 2), and a new prescribed `near_row` is inserted; far-wake agglomeration
/// (merge_far_rows with merge_after_rows); drop the oldest rows beyond an age of
/// max_ring_rows steps. Returns how many points the guard moved.
int advance_wake(Wake& wake, const std::vector<Vec3>& velocity, double dt, const std::vector<Vec3>& near_row,
                 int max_ring_rows, const SurfaceGuard& guard, int merge_after_rows = 0);

/// Far-wake agglomeration: two neighbouring ring rows of the same span s whose age (the
/// first one's point row) is at least merge_after_rows x s become one ring row of span 2s
/// between their outer point rows; the point row between them goes. The merged strength of
/// each strip is the length-weighted mean of the two, so the strip keeps its streamwise
/// vortex lines' circulation and the sheet's doublet moment (its far field), and the
/// spanwise vorticity of the dropped line moves to its neighbours. Ages double with each
/// level, so a wake of n rows holds about merge_after_rows (1 + log2(n / merge_after_rows)
/// / 2) ring rows. 0: off. Returns the number of merges.
int merge_far_rows(Wake& wake, int merge_after_rows);

}  // namespace telltale::aero
