// SPDX-License-Identifier: GPL-3.0-or-later
// The hull above water as a closed body once mirrored in Z = 0 (docs/theory.md §2:
// topsides plus deck). Hull along +X from the stem (the course is along -X, so the bow
// leads); each station is a loop up the starboard topside, across the deck and down the
// port topside; a transom (or a blunt bow) is closed by a flat face.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "bodies/body_mesh.h"
#include "bodies/separation.h"

namespace telltale::bodies {

struct HullSpec {
  double length_m = 10.0;               ///< stem head to transom at the sheer
  double beam_m = 3.0;                  ///< maximum beam at the sheer
  double freeboard_m = 1.0;             ///< at the lowest point of the sheer
  double sheer_bow_m = 0.3;             ///< rise of the sheer at the stem above its lowest point
  double sheer_stern_m = 0.1;           ///< rise at the transom
  double lowest_sheer_fraction = 0.65;  ///< where the sheer is lowest, fraction of length from the stem
  double max_beam_fraction = 0.55;      ///< where the beam is largest
  double entry_exponent = 2.0;          ///< half-breadth 1 - (1 - x/x_max)^k forward: 1 a wedge, 2 parabolic
  double transom_beam_fraction = 0.7;   ///< transom beam / beam (0: a canoe stern)
  double stem_rake_m = 0.5;             ///< the stem at the waterline lies this far aft of the stem head
  double transom_rake_m = 0.0;          ///< the transom's top lies this far aft of its foot
  double flare = 0.1;                   ///< waterline half-breadth = (1 - flare) x sheer half-breadth
  Vec3 stem_head_gff_m = Vec3::Zero();  ///< x and y of the stem (z is ignored: the water is Z = 0)
  int n_length = 40;                    ///< stations - 1 (full-cosine: fine at stem and transom)
  int n_side = 6;                       ///< panels up each topside
  int n_deck = 8;                       ///< panels across the deck
  /// An offset table instead of the parametric form (docs/project-format.md `hull`): the
  /// file name as the project names it (relative to the project file), and its text, read
  /// when the project is loaded. Empty: the parametric hull. With a table the hull's
  /// stations are the table's, x_m and y_m measured from stem_head_gff_m; n_side and n_deck
  /// still set the panels, the other shape fields are not used.
  std::string offsets_csv;
  std::string offsets_csv_text;
  BaseFlowOptions base_flow;  ///< the transom's base flow in a run (off by default)
  void validate(Validator& v) const;
};

/// A station: the starboard topside from the waterline (z = 0) up to the sheer, each
/// point (x, y >= 0, z), z increasing.
using Station = std::vector<Vec3>;

/// The closed (with its image) hull through the stations, bow first (x increasing); every
/// station has the same number of points. n_deck panels across the deck.
BodyMesh hull_from_stations(const std::vector<Station>& stations, int n_deck);

/// The parametric hull's stations (spec.n_length + 1, full-cosine from the stem; each
/// spec.n_side + 1 points up the starboard topside), x including stem_head_gff_m.x(), y the
/// half-breadth (stem_head_gff_m.y() not added): what parametric_hull_mesh meshes, and
/// what an offset table of this hull lists (tests/bodies/hull_offsets_test.cpp).
std::vector<Station> parametric_hull_stations(const HullSpec& spec);

BodyMesh parametric_hull_mesh(const HullSpec& spec);

/// The hull of `spec`: from its offset table when it has one (moved to stem_head_gff_m),
/// else the parametric hull. Throws ValidationError (the table's line and field).
BodyMesh hull_mesh(const HullSpec& spec);

/// An offset table as CSV text: a header "x_m,z_m,y_m" then one row per point, the
/// points of a station consecutive (same x_m), from the waterline (z_m = 0) up to the
/// sheer, y_m the half-breadth (>= 0). Each station is resampled to n_side panels equally
/// spaced along its topside. Throws ValidationError naming the line and the field.
BodyMesh hull_from_offsets_csv_text(const std::string& csv, int n_side, int n_deck);
BodyMesh hull_from_offsets_csv(const std::filesystem::path& path, int n_side, int n_deck);

}  // namespace telltale::bodies
