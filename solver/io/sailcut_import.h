// SPDX-License-Identifier: GPL-3.0-or-later
// Sailcut import (docs/sailcut-import.md): Sailcut CAD's sail definition (`.saildef`,
// Sailcut 1.4) read into a Telltale sail — plan, mould stations and camber family.
//
// Sailcut builds its 3-D sail in its own frame (millimetres; x aft, y up, z the depth to
// leeward) from four corners: tack, head (top of the luff), peak (end of the gaff; the head
// for a triangular sail) and clew. Each edge is the straight line between its corners
// plus a round R * RoundP(s, P) laid off perpendicular to it, RoundP two parabolas
// meeting at 1 at the fraction P of the edge. At height y the chord is horizontal, from
// the luff (or gaff) to the leech; the depth is chord * profile(x/c), the profile
// interpolated in height between Sailcut's three (depth, kleech, kluff) profiles; the
// chord is then turned about the vertical through its luff end by sheetDeg + twistDeg * h,
// h the height fraction of the straight leech. These are Sailcut's formulas (its
// sailworker.cpp, sailmould.cpp and sailcalc.cpp, GPL-2.0-or-later), written anew here.
//
// Telltale's mould (geometry/sail.h) has the same horizontal-chord kinematics, so the
// luff, the rising foot with its round, the gaff, the chords' twist, the leech (by points)
// and the camber (the sailcut family) map field by field (docs/sailcut-import.md).
#pragma once
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "core/types.h"
#include "coupling/case.h"
#include "geometry/sail.h"
#include "io/project.h"

namespace telltale::io {

/// One of Sailcut's three mould profiles: depth / chord, and its leech and luff shape factors.
struct SailcutProfile {
  double depth = 0.0;
  double kleech = 0.0;
  double kluff = 0.0;
};

/// The fields of a `.saildef` that shape the sail (lengths in mm, angles in degrees, as in
/// the file). The cloth, seam, hem and panel fields are read past: they cut the panels,
/// not the surface.
struct SailcutDefinition {
  std::string sail_id;
  std::string sail_type;  ///< "MAINSAIL" or "JIB" ("WING" is refused)
  std::string sail_cut;   ///< CROSS, TWIST, HORIZONTAL, VERTICAL, RADIAL, MITRE, MITRE2 (panels only)
  double fore_i = 0, fore_j = 0, tack_x = 0, tack_y = 0;
  double luff_l = 0, rake = 0, gaff_deg = 0, gaff_l = 0, foot_l = 0, leech_l = 0;
  double luff_r = 0, gaff_r = 0, leech_r = 0, foot_r = 0;
  int luff_rp = 50, gaff_rp = 50, leech_rp = 50, foot_rp = 50;
  double twist_deg = 0, sheet_deg = 0;
  int vertpos = 40;  ///< height of the middle profile, % of the tack-to-peak height
  std::array<SailcutProfile, 3> profiles;
};

/// Parses and checks a definition. Throws ValidationError listing every problem, each
/// naming `source`, the field, its value and the limit (or the missing field).
SailcutDefinition parse_saildef(const std::string& text, const std::string& source = "saildef");
/// Reads the file (IoError if it cannot) and parses it.
SailcutDefinition read_saildef(const std::filesystem::path& path);

/// Sailcut's surface, evaluated as Sailcut evaluates it, in Sailcut's frame [mm].
class SailcutSurface {
 public:
  explicit SailcutSurface(const SailcutDefinition& def);  ///< def as parse_saildef returns it

  Vec3 tack() const { return tack_; }
  Vec3 head() const { return head_; }
  Vec3 peak() const { return peak_; }
  Vec3 clew() const { return clew_; }
  /// The luff curve at fraction s of the straight luff (tack 0, head 1), z = 0.
  Vec3 luff_point(double s) const;
  /// x of the forward end of the chord at height y: the luff curve, the gaff above the head
  /// (the tack's x below the tack, the peak's above the peak).
  double luff_x(double y) const;
  /// x of the leech curve at height y (the clew's x below the clew, the peak's above the peak).
  double leech_x(double y) const;
  /// The interpolated profile at height fraction h (tack 0, peak 1), Sailcut's rule.
  SailcutProfile profile_at(double h) const;
  /// Chord angle at height y [deg]: sheetDeg + twistDeg * (height fraction of the leech).
  double twist_deg_at(double y) const;

  /// The 3-D point of the flat point (x, y) [mm], as Sailcut's Zpoint makes it: the depth
  /// of the profile at that height laid off in +z, then the chord turned by the twist about
  /// the vertical through its forward end (the head above the head, the tack below the tack).
  Vec3 mould_point(double x, double y) const;

  /// What Sailcut's Zpoint needs of the chord at height y (x does not change it).
  struct Chord {
    double y = 0, x_fwd = 0, length = 0, twist_deg = 0, pivot_x = 0;
    SailcutProfile profile;
    double z_max = 1.0;          ///< the raw profile's maximum (its normalisation)
    Vec3 point(double x) const;  ///< mould_point(x, y)
  };
  Chord chord_at(double y) const;

  /// Sailcut's profile z / chord at x / chord, for a profile (its formula, normalised so that
  /// the depth is reached at the profile's maximum).
  static double profile_z(const SailcutProfile& p, double x);
  /// x / chord of the profile's maximum depth.
  static double profile_draft(const SailcutProfile& p);

 private:
  SailcutDefinition def_;
  Vec3 tack_, head_, peak_, clew_;
};

/// Sailcut's frame [mm] to Telltale's GFF [m]: x aft stays X, Sailcut's depth z (to
/// leeward) is +Y (Telltale's sails are built for port tack, leeward +Y), y up is Z.
Vec3 sailcut_to_gff_m(const Vec3& p_sailcut_mm);

/// What the import made, with what it had to approximate (one line each, for the user).
struct SailcutImport {
  coupling::SailCase sail;
  std::vector<std::string> notes;
};

/// The Telltale sail of a definition: the luff (tack, head, luff round) as given; the leech
/// by points (SailPlan::leech_offsets), Sailcut's chord at kMaxLeechOffsets heights evenly
/// up the luff; kMaxMouldStations stations evenly up the luff with Sailcut's depth, kleech,
/// kluff and twist there, in the sailcut camber family (Sailcut's own profile).
SailcutImport import_sailcut(const SailcutDefinition& def);

/// A new project holding the one imported sail (every other setting its default).
Project project_with_sail(const SailcutImport& imported);

}  // namespace telltale::io
