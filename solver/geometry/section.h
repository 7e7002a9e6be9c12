// SPDX-License-Identifier: GPL-3.0-or-later
// THE section of a sail (one definition for stripes.csv, sections.csv, summary.json's
// stripes and the GUI's section; docs/architecture.md "Definitions"): the material line
// that starts at a fraction of the luff's arc length, as a draft stripe printed on the
// cloth. Its chord frame and the camber depth of its points are defined here too.
#pragma once
#include <vector>

#include "core/types.h"

namespace telltale::geometry {

/// The cut at height fraction h: h is measured as arc length along the luff column
/// (i = 0), which gives a fractional grid line j + t; the cut is that same fractional
/// line on every column (linear between the two j-lines), one point per column i, luff
/// to leech [GFF, m]. The j-lines of a mould mesh are lines of constant v, and a flying
/// shape deforms them with the cloth, so the cut is the material line that starts at
/// fraction h up the luff: the way a draft stripe printed on the sail behaves. On a mould
/// mesh the cut is the chord line at v = h exactly when h falls on a j-line, and to
/// O(dv^2) between j-lines. Throws ValidationError if h is outside [0, 1], the grid is
/// smaller than 3 x 2, or a vertex is not finite.
std::vector<Vec3> cut_section(const StructuredGrid& sail, double height_fraction);

/// The chord frame of a section (points luff -> leech): the chord line from the first
/// to the last point, and the direction, normal to it, of the point farthest from it.
struct SectionFrame {
  Vec3 luff_gff_m = Vec3::Zero();
  Vec3 chord_dir = Vec3::UnitX();   ///< unit, luff -> leech
  Vec3 camber_dir = Vec3::Zero();   ///< unit, normal to chord_dir; zero for a straight section
  double chord_m = 0.0;             ///< |last - first|
  std::vector<double> chordwise_m;  ///< per point: distance along chord_dir from the luff point
  std::vector<double> offset_m;     ///< per point: signed offset along camber_dir
  std::vector<double> depth_m;      ///< per point: camber depth (distance from the chord line)
};

/// Needs at least 2 points with distinct ends (else chord_dir is not finite; callers check).
SectionFrame section_frame(const std::vector<Vec3>& section);

/// Camber depth of every node [m], i-fastest: the distance of node (i, j) from the chord
/// line of row j (luff node to leech node). Row j is the section at the luff fraction of
/// node (0, j), so this is section_frame(row).depth_m: the "camber depth" display field.
std::vector<double> camber_depth_m(const StructuredGrid& grid);

}  // namespace telltale::geometry
