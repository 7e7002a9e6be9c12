// SPDX-License-Identifier: GPL-3.0-or-later
// Sail plan, rig and mould surface (docs/theory.md §2). Frame: the GFF (X downwind/aft,
// Y starboard, Z up, water Z = 0). The course is along -X, so a luff lies at smaller X
// than its leech. Sails are built for PORT tack: wind from port, leeward is +Y, so the
// sheeting angle and the camber both move the sail towards +Y (starboard tack is the
// mirror image in Y and is not built here).
#pragma once
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/types.h"
#include "core/validation.h"
#include "geometry/camber.h"
#include "geometry/interp.h"

namespace telltale::geometry {

/// One mould station. Values between stations come from a monotone cubic Hermite
/// (Fritsch-Carlson / PCHIP) through the stations: C1, no overshoot, so a camber or
/// draft never leaves the range the stations span. Outside the first/last station the
/// end value is held.
struct MouldStation {
  double height_fraction = 0.0;  ///< v along the luff, 0 foot .. 1 head (above 1 up a gaff)
  double camber_ratio = 0.1;     ///< max camber / chord
  double draft_fraction = 0.5;   ///< x/c of max camber (used by the parabolic family only)
  double twist_deg = 0.0;        ///< chord angle relative to the foot chord, + opens the leech to +Y
  double leech_factor = 0.0;     ///< Sailcut's kleech (the sailcut family only)
  double luff_factor = 0.0;      ///< Sailcut's kluff (the sailcut family only)
};

/// A point of the leech given as a chord offset: at height fraction v the chord is the
/// straight foot-to-head chord plus the roach plus this offset [m], + aft (along the
/// horizontal chord). Monotone cubic between points, the end values held beyond them, zero
/// with no points. A hollow leech, a roach of any shape, a Sailcut leech: any of these.
struct LeechOffset {
  double height_fraction = 0.0;  ///< v along the luff, 0 foot .. 1 head (above 1 up a gaff)
  double offset_m = 0.0;         ///< added to the chord, + aft
};

enum class LuffInput { kHeadPoint, kLengthAndRake };

/// The shape of an edge round (foot, gaff), Sailcut's RoundP: two parabolas meeting at 1 at
/// the fraction `position` of the edge (0.01 .. 0.99), 0 at both ends; 4 t (1 - t) at 0.5.
double edge_round(double t, double position);
/// Its slope d/dt.
double edge_round_slope(double t, double position);
enum class RoachShape {
  kParabolic,  ///< offset r * 4 v (1 - v)
  kSine,       ///< offset r * sin(pi v)
};

/// Planform and mould of one sail, in the upright boat frame (= GFF when heel and
/// leeway are zero). All lengths in metres, angles in degrees.
struct SailPlan {
  std::string name = "sail";
  Vec3 tack_gff_m{0.0, 0.0, 1.0};
  LuffInput luff_input = LuffInput::kHeadPoint;
  Vec3 head_gff_m{0.0, 0.0, 11.0};  ///< used when luff_input == kHeadPoint
  double luff_length_m = 10.0;      ///< used when luff_input == kLengthAndRake
  double luff_rake_deg = 0.0;       ///< ... head moves aft (+X) for a positive rake
  /// Luff curve (mast bend / luff round): max offset at mid-luff, parabolic 4 v (1 - v),
  /// perpendicular to the luff in the plane of the luff and the X axis; + is forward (-X).
  double luff_curve_m = 0.0;
  double foot_chord_m = 5.0;
  double head_chord_m = 2.0;
  /// Roach: max leech offset from the straight clew-to-head-leech line, measured
  /// perpendicular to that line in the flat (unsheeted) sail plane; negative = hollow.
  double roach_m = 0.0;
  RoachShape roach_shape = RoachShape::kParabolic;
  /// The leech by points (see LeechOffset); empty: the straight leech plus the roach.
  std::vector<LeechOffset> leech_offsets;
  /// Chord angle at the foot from the centreline (X), + moves the leech to +Y.
  double sheeting_angle_deg = 0.0;
  /// A rising foot: the clew is the leech end of the chord at this luff fraction (0: the
  /// foot chord, a level foot), and the foot runs straight from the tack up to it.
  double clew_height_fraction = 0.0;
  /// Foot round [m]: the foot's largest offset from the straight tack-to-clew line, in the
  /// flat sail plane, + below it; largest at `foot_round_position` of the foot (Sailcut's
  /// two parabolas, RoundP; 0.5: the parabola 4 t (1 - t)).
  double foot_round_m = 0.0;
  double foot_round_position = 0.5;
  /// A gaff [m]: the head is then the throat, and the sail's fourth corner, the peak, is
  /// `gaff_length_m` from it, turned `gaff_angle_deg` aft from the luff's direction (0: the
  /// luff continued, 90: square to it). 0: no gaff, a three-cornered sail.
  double gaff_length_m = 0.0;
  double gaff_angle_deg = 45.0;
  /// Gaff round [m], + above the straight head-to-peak line, largest at `gaff_round_position`.
  double gaff_round_m = 0.0;
  double gaff_round_position = 0.5;
  std::vector<MouldStation> stations{{0.0, 0.1, 0.5, 0.0}, {1.0, 0.1, 0.5, 0.0}};
  CamberFamily camber_family = CamberFamily::kNacaA08;

  /// Head point from either luff input.
  Vec3 head_point_gff_m() const;
  /// The peak: the gaff's end (the head without a gaff).
  Vec3 peak_point_gff_m() const;
  /// The peak's height above the tack in luff heights (head - tack in Z): the mould's
  /// height fraction of the peak, 1 without a gaff; stations and leech points reach up to it.
  double peak_height_fraction() const;
  /// A plain sail: three corners and a level, straight foot. Its (u, v) square is the
  /// mould's chord fraction and luff fraction, as before rising feet and gaffs existed.
  bool plain() const;
  /// Every field checked; messages are prefixed by `prefix` (e.g. "sails[1].").
  Validator validate(const std::string& prefix = "") const;
};

/// Heel and leeway of the whole rig. Applied as p_gff = Rx(-heel) * Rz(+leeway) * p_boat:
/// leeway first about Z (positive turns the bow, at -X, towards windward -Y on port
/// tack, so the sails see less incidence), then heel about the GFF X axis through the
/// origin on the water plane (positive heels the mast to leeward, +Y).
struct RigAttitude {
  double heel_deg = 0.0;
  double leeway_deg = 0.0;
  Validator validate(const std::string& prefix = "") const;
  Vec3 to_gff(const Vec3& p_boat_m) const;
  /// Rotation only (for directions).
  Eigen::Matrix3d rotation() const;
};

/// The mould surface S(u, v) of one sail: u in [0,1] luff -> leech (chord fraction
/// x/c, not arc length), v in [0,1] foot -> head (fraction along the straight luff).
/// The chord at v is the straight horizontal line from the luff point L(v) to the leech
/// point; it makes the angle sheeting + twist(v) - twist(0) with X (rotation about the
/// vertical through L(v), so chords stay horizontal). The camber is laid off
/// perpendicular to the chord in the horizontal plane, to leeward (+Y side).
///
/// A rising or rounded foot, or a gaff (docs/theory.md §2): the mould is the same family of
/// horizontal chords, extended below the tack (the tack's chord moved down) and above the
/// head (the chord's forward end on the gaff, turned about the vertical through the head,
/// its length tapering to nothing at the peak), and the sail is the part of it inside the
/// four edges luff, foot (tack to clew), leech (clew to peak) and head or gaff. (u, v) is
/// then a Coons patch of those edges in the flat coordinates (distance aft of the chord's
/// pivot, height fraction): u = 0 the luff, u = 1 the leech, v = 0 the foot, v = 1 the head
/// chord or the gaff. A plain sail (SailPlan::plain) keeps the square exactly.
class MouldSurface {
 public:
  /// Throws ValidationError if plan or attitude is invalid.
  explicit MouldSurface(SailPlan plan, RigAttitude attitude = {});

  Vec3 point(double u, double v) const;  ///< GFF [m]
  Vec3 d_du(double u, double v) const;   ///< dS/du [m]
  Vec3 d_dv(double u, double v) const;   ///< dS/dv [m] (central difference, h = 1e-6)
  /// Unit normal d_du x d_dv: points to WINDWARD (-Y for an upright port-tack sail).
  Vec3 normal(double u, double v) const;

  // Interpolated mould quantities at height fraction v (up to the peak's on a gaff).
  double chord_m(double v) const;
  double camber_ratio(double v) const;
  /// The stations' draft_fraction at v (the parabolic family's draft); for the sailcut
  /// family, the draft of its line at v (set by the factors).
  double draft_fraction(double v) const;
  double leech_factor(double v) const;
  double luff_factor(double v) const;
  double twist_deg(double v) const;  ///< relative to the foot: twist(v) - twist(0)
  double chord_angle_deg(double v) const { return plan_.sheeting_angle_deg + twist_deg(v); }
  Vec3 luff_point_boat_m(double v) const;  ///< before heel/leeway

  const SailPlan& plan() const { return plan_; }
  const RigAttitude& attitude() const { return attitude_; }

  /// The mould's flat coordinates of the sail point (u, v): xi, the distance aft of the
  /// chord's pivot along it [m], and w, the chord's height fraction (u and v themselves
  /// times the chord on a plain sail).
  Eigen::Vector2d flat_point(double u, double v) const;

 private:
  Vec3 point_boat(double u, double v) const;
  // The general mould: the chord at height fraction w, xi [m] aft of its pivot.
  Vec3 mould_boat(double xi, double w) const;
  double height_m(double w) const;                    // Z of the chord
  Vec3 pivot_boat_m(double w) const;                  // the chord turns about the vertical through this
  double forward_offset_m(double w) const;            // the chord's forward end, aft of the pivot (gaff)
  double w_at_height(double z) const;                 // height_m's inverse
  Eigen::Vector2d flat_of(double x, double z) const;  // boat X, Z of the flat sail to (xi, w)
  Eigen::Vector2d gaff_flat_xz(double t) const;       // the gaff curve, t 0 head .. 1 peak

  bool plain_ = true;
  double w_clew_ = 0.0, w_peak_ = 1.0;
  Vec3 peak_m_;

  SailPlan plan_;
  RigAttitude attitude_;
  Eigen::Matrix3d rotation_;
  Vec3 head_m_;
  Vec3 luff_curve_dir_;  // unit, forward, in the plane of luff and X
  double roach_factor_;  // chord extension per metre of perpendicular roach
  MonotoneCubic camber_, draft_, twist_, kleech_, kluff_, leech_offset_;
};

/// Termination of a closest-point search.
enum class ProjectionStatus { kConverged, kIterationLimit };

struct SurfaceProjection {
  double u = 0.0;
  double v = 0.0;
  Vec3 point_gff_m = Vec3::Zero();  ///< S(u, v)
  double distance_m = 0.0;          ///< |q - S(u, v)|
  int iterations = 0;
  ProjectionStatus status = ProjectionStatus::kIterationLimit;
};

/// Closest point of the mould to q (u, v clamped to [0,1]): coarse 11 x 11 search, then
/// Gauss-Newton on (u, v) with the bounds as an active set. Tolerance 1e-10 in (u, v).
/// Throws ValidationError if q is not finite or max_iterations is outside [1, 10000].
SurfaceProjection project(const MouldSurface& surface, const Vec3& q_gff_m, int max_iterations = 50);

/// Several sails, one attitude.
struct Rig {
  std::vector<SailPlan> sails;
  RigAttitude attitude;
  Validator validate() const;
  /// One mould per sail, in order. Throws ValidationError if the rig is invalid.
  std::vector<MouldSurface> mould_surfaces() const;
};

/// The paper's Test 2 sail (validation A3): tack (0,0,1), vertical luff 10 m, foot
/// chord 5 m, head chord 2 m, no roach, sheeting 13.5 deg, NACA a=0.8 f/c 0.125 at
/// every height, no twist. With an apparent wind beta = 25 deg: 11.5 deg incidence.
SailPlan paper_test2_sail();

}  // namespace telltale::geometry
