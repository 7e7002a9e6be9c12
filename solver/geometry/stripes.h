// SPDX-License-Identifier: GPL-3.0-or-later
// Sail-shape analysis ("draft stripes", the sailmaker's shape description): for a sail given as a
// StructuredGrid (mould or flying shape), cut the section at a height fraction and report what sailmakers and
// sail-photo tools report: chord, camber %, draft %, entry and exit angles, twist relative to the foot, chord
// angle to the centreline.
#pragma once
#include <vector>

#include "core/types.h"

namespace telltale::geometry {

enum class StripeStatus {
  kOk,
  kDegenerateChord,  ///< luff and leech points coincide: only points are filled in
};

struct StripeSection {
  double height_fraction = 0.0;
  /// The cut, luff -> leech, one point per grid column i [GFF, m].
  std::vector<Vec3> points_gff_m;
  double chord_m = 0.0;          ///< |leech point - luff point|
  double camber_percent = 0.0;   ///< 100 * max distance from the chord line / chord
  double draft_percent = 0.0;    ///< 100 * chordwise position of that max / chord
  double entry_angle_deg = 0.0;  ///< tangent at the luff vs the chord line (+ for a normal camber)
  double exit_angle_deg = 0.0;   ///< tangent at the leech vs the chord line (+ for a normal camber)
  double chord_angle_deg = 0.0;  ///< horizontal projection of the chord, from +X (+ towards +Y)
  double twist_deg = 0.0;        ///< chord_angle_deg minus the foot section's (height 0)
  StripeStatus status = StripeStatus::kOk;
};

/// The cut at height fraction h: h is measured as arc length along the luff column
/// (i = 0), which gives a fractional grid line j + t; the cut is that same fractional
/// line on every column (linear between the two j-lines). The j-lines of a mould mesh
/// are lines of constant v, and a flying shape deforms them with the cloth, so the cut
/// is the material line that starts at fraction h up the luff: the way a draft stripe
/// printed on the sail behaves. On a mould mesh the cut is the chord line at v = h
/// exactly when h falls on a j-line, and to O(dv^2) between j-lines.
/// Throws ValidationError if h is outside [0, 1], the grid is smaller than 3 x 2, or a
/// vertex is not finite.
std::vector<Vec3> cut_section(const StructuredGrid& sail, double height_fraction);

/// Analyses the cut at h (see cut_section). Camber and draft: the largest distance from
/// the chord line among the cut points, refined by the parabola through that point and
/// its two neighbours (exact for a parabolic section, O(h^2) otherwise). Entry / exit:
/// slope at the end of the parabola through the first / last three points in the
/// chord frame (exact for a parabola, O(h^2) otherwise).
StripeSection analyse_stripe(const StructuredGrid& sail, double height_fraction);

/// analyse_stripe at each height (default: 1/4, 1/2, 3/4, the usual stripe heights).
std::vector<StripeSection> analyse_stripes(const StructuredGrid& sail,
                                           const std::vector<double>& height_fractions = {0.25, 0.5, 0.75});

}  // namespace telltale::geometry
