// SPDX-License-Identifier: GPL-3.0-or-later
// Test bodies and the mast (docs/theory.md §2: "Mast: a closed body (circular or
// elliptic section)").
#pragma once
#include "bodies/body_mesh.h"
#include "bodies/separation.h"

namespace telltale::bodies {

/// Body of revolution about the X axis: radius r(x) given as (x, r) stations from the
/// nose (r = 0) to the tail (r = 0), n_around panels round. Poles close with triangles.
BodyMesh revolution_mesh(const std::vector<double>& x_m, const std::vector<double>& r_m, int n_around,
                         const Vec3& centre_gff_m);

/// Sphere of radius r_m at centre: n_lat panels pole to pole (equal polar angle), n_lon
/// round the X axis. Throws ValidationError for r_m <= 0 or counts outside [3, 2000].
BodyMesh sphere_mesh(double radius_m, int n_lat, int n_lon, const Vec3& centre_gff_m = Vec3::Zero());

/// Prolate spheroid with semi-axes a (along X) >= b: x = -a cos(t), r = b sin(t), n_lat
/// panels in t (equal steps: small panels at the blunt-enough nose and tail).
BodyMesh spheroid_mesh(double a_m, double b_m, int n_lat, int n_lon, const Vec3& centre_gff_m = Vec3::Zero());

enum class MastSection {
  kCircular,    ///< diameter = chord_m (thickness_m is not used)
  kElliptical,  ///< semi-axes chord/2 and thickness/2
  kWingMast,    ///< NACA 00xx thickness form, closed trailing edge, round nose forward
};

struct MastSpec {
  MastSection section = MastSection::kCircular;
  double chord_m = 0.2;            ///< fore-and-aft length of the section
  double thickness_m = 0.2;        ///< athwartships width (elliptical and wing sections)
  double rotation_rad = 0.0;       ///< chord direction from +X, positive toward +Y (about +Z)
  Vec3 foot_gff_m = Vec3::Zero();  ///< centre of the base section (z = 0: on the water)
  double height_m = 4.0;           ///< base to masthead
  int n_around = 32;               ///< panels round the section
  int n_height = 40;               ///< panels base to masthead
  int n_cap = 4;                   ///< rings on each closing cap
  LeeBubbleOptions bubble;         ///< the lee bubble in a run (off by default)
  void validate(Validator& v) const;
};

/// A mast standing at foot_gff_m, vertical, closed by a flat cap at the masthead and, when
/// the base is above the water, at the base too. A base on Z = 0 is left open and the mesh
/// is mirror_z0 (its image closes it). Spacing up the mast: half-cosine, fine at the
/// masthead (and full cosine, fine at both ends, for a closed base).
BodyMesh mast_mesh(const MastSpec& spec);

/// Section outline, counter-clockwise seen from +Z, n points (not repeated), chord along
/// +X before rotation, the centre of the section at the origin.
std::vector<Eigen::Vector2d> section_outline(const MastSpec& spec);

}  // namespace telltale::bodies
