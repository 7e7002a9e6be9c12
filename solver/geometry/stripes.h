// SPDX-License-Identifier: GPL-3.0-or-later
// Sail-shape analysis ("draft stripes", the sailmaker's shape description): for a sail given as a
// StructuredGrid (mould or flying shape), cut the section at a height fraction and report what sailmakers and
// sail-photo tools report: chord, camber %, draft %, entry and exit angles, twist relative to the foot, chord
// angle to the centreline.
#pragma once
#include <vector>

#include "core/types.h"
#include "geometry/section.h"  // cut_section: the section analysed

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

/// Analyses the cut at h (geometry/section.h cut_section, the one definition of a
/// section; camber depth and chord frame from section_frame). Camber and draft: the largest distance from
/// the chord line among the cut points, refined by the parabola through that point and
/// its two neighbours (exact for a parabolic section, O(h^2) otherwise). Entry / exit:
/// slope at the end of the parabola through the first / last three points in the
/// chord frame (exact for a parabola, O(h^2) otherwise).
StripeSection analyse_stripe(const StructuredGrid& sail, double height_fraction);

/// analyse_stripe at each height (default: 1/4, 1/2, 3/4, the usual stripe heights).
std::vector<StripeSection> analyse_stripes(const StructuredGrid& sail,
                                           const std::vector<double>& height_fractions = {0.25, 0.5, 0.75});

}  // namespace telltale::geometry
