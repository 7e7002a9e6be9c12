// SPDX-License-Identifier: GPL-3.0-or-later
// The one place where the limits of the sail-plan fields are written. Rules between
// fields (luff angle, luff curve and roach relative to the luff) stay in sail.cpp.
#include "geometry/sail_table.h"

namespace telltale::geometry {

const opt::EnumNames<LuffInput> kLuffInputNames{{LuffInput::kHeadPoint, "head_point"},
                                                {LuffInput::kLengthAndRake, "length_and_rake"}};
const opt::EnumNames<RoachShape> kRoachShapeNames{{RoachShape::kParabolic, "parabolic"},
                                                  {RoachShape::kSine, "sine"}};
const opt::EnumNames<CamberFamily> kCamberFamilyNames{{CamberFamily::kNacaA08, "naca_a08"},
                                                      {CamberFamily::kCircularArc, "circular_arc"},
                                                      {CamberFamily::kParabolic, "parabolic"},
                                                      {CamberFamily::kSailcut, "sailcut"}};
const opt::EnumNames<Spacing> kSpacingNames{
    {Spacing::kEqual, "equal"}, {Spacing::kFullCosine, "full_cosine"}, {Spacing::kHalfCosine, "half_cosine"}};

namespace {

#define TT_REF(member)   \
  [](auto& o) -> auto& { \
    return o.member;     \
  }

// Lengths: a sail fits in a 200 m box (the largest rigs are ~100 m).
constexpr double kMaxLength_m = 200.0;
// Heights of stations and leech points: a gaff's peak is up to 3 luff heights above the tack
// (each is also held to the peak's own height fraction, sail.cpp).
constexpr double kMaxHeightFraction = 3.0;

opt::Table<SailPlan> make_plan() {
  using P = SailPlan;
  return {
      opt::vec3<P>("tack_gff_m", "Tack", "m", -1000.0, 1000.0, "tack point (z >= 0)", TT_REF(tack_gff_m)),
      opt::enumeration<P>("luff_input", "Luff input", kLuffInputNames, "how the luff is given",
                          TT_REF(luff_input)),
      opt::vec3<P>("head_gff_m", "Head", "m", -1000.0, 1000.0, "head point (`head_point`)",
                   TT_REF(head_gff_m)),
      opt::scalar<P>("luff_length_m", "Luff length", "m", 0.1, kMaxLength_m,
                     "luff length (`length_and_rake`)", TT_REF(luff_length_m)),
      opt::scalar<P>("luff_rake_deg", "Luff rake", "deg", -45.0, 45.0,
                     "luff rake, + moves the head aft (`length_and_rake`)", TT_REF(luff_rake_deg)),
      opt::scalar<P>("luff_curve_m", "Luff curve", "m", -5.0, 5.0,
                     "mast bend / luff round at mid-luff, + forward; within 10% of the luff",
                     TT_REF(luff_curve_m)),
      opt::scalar<P>("foot_chord_m", "Foot chord", "m", 0.01, 100.0, "foot chord", TT_REF(foot_chord_m)),
      opt::scalar<P>("head_chord_m", "Head chord", "m", 0.001, 100.0, "head chord", TT_REF(head_chord_m)),
      opt::scalar<P>("roach_m", "Roach", "m", -10.0, 10.0,
                     "leech roach (negative = hollow); -5% .. 30% of the luff", TT_REF(roach_m)),
      opt::enumeration<P>("roach_shape", "Roach shape", kRoachShapeNames, "roach distribution",
                          TT_REF(roach_shape)),
      opt::scalar<P>("sheeting_angle_deg", "Sheeting angle", "deg", -45.0, 60.0,
                     "foot chord angle from the centreline, + to leeward", TT_REF(sheeting_angle_deg)),
      opt::enumeration<P>("camber_family", "Camber family", kCamberFamilyNames, "camber line",
                          TT_REF(camber_family)),
      opt::scalar<P>("clew_height_fraction", "Clew height", "", 0.0, 0.9,
                     "rising foot: the clew ends the chord at this height fraction (0: level foot)",
                     TT_REF(clew_height_fraction)),
      opt::scalar<P>("foot_round_m", "Foot round", "m", -25.0, 25.0,
                     "foot round below the tack-clew line; within 25% of the foot chord",
                     TT_REF(foot_round_m)),
      opt::scalar<P>("foot_round_position", "Foot round position", "", 0.01, 0.99,
                     "where the foot round is largest, fraction of the foot", TT_REF(foot_round_position)),
      opt::scalar<P>("gaff_length_m", "Gaff length", "m", 0.0, 100.0,
                     "gaff from the head to the peak (0: no gaff, three corners)", TT_REF(gaff_length_m)),
      opt::scalar<P>("gaff_angle_deg", "Gaff angle", "deg", 0.0, 180.0,
                     "gaff angle from the luff, turned aft; the gaff must rise", TT_REF(gaff_angle_deg)),
      opt::scalar<P>("gaff_round_m", "Gaff round", "m", -25.0, 25.0,
                     "gaff round above the head-peak line; within 25% of the gaff", TT_REF(gaff_round_m)),
      opt::scalar<P>("gaff_round_position", "Gaff round position", "", 0.01, 0.99,
                     "where the gaff round is largest, fraction of the gaff", TT_REF(gaff_round_position)),
  };
}

opt::Table<MouldStation> make_station() {
  using M = MouldStation;
  return {
      opt::scalar<M>("height_fraction", "Height", "", -1.0, kMaxHeightFraction,
                     "v along the luff, 0 tack .. 1 head; above 1 up a gaff, below 0 under a foot round",
                     TT_REF(height_fraction)),
      opt::scalar<M>("camber_ratio", "Camber", "", 0.0, kMaxCamberRatio, "max camber / chord",
                     TT_REF(camber_ratio)),
      opt::scalar<M>("draft_fraction", "Draft", "", kMinDraftFraction, kMaxDraftFraction,
                     "x/c of max camber (parabolic family)", TT_REF(draft_fraction)),
      opt::scalar<M>("twist_deg", "Twist", "deg", -60.0, 60.0, "chord angle relative to the foot chord",
                     TT_REF(twist_deg)),
      opt::scalar<M>("leech_factor", "Leech factor", "", 0.0, kMaxLeechFactor,
                     "Sailcut's kleech: flattens the exit (sailcut family)", TT_REF(leech_factor)),
      opt::scalar<M>("luff_factor", "Luff factor", "", 0.0, kMaxLuffFactor,
                     "Sailcut's kluff: draft forward, rounder entry (sailcut family)", TT_REF(luff_factor)),
  };
}

opt::Table<LeechOffset> make_leech_offset() {
  using L = LeechOffset;
  return {
      opt::scalar<L>("height_fraction", "Height", "", 0.0, kMaxHeightFraction,
                     "v along the luff, 0 foot .. 1 head; above 1 up a gaff, to the peak",
                     TT_REF(height_fraction)),
      opt::scalar<L>("offset_m", "Chord offset", "m", -100.0, 100.0,
                     "added to the chord at that height, + aft", TT_REF(offset_m)),
  };
}

opt::Table<RigAttitude> make_attitude() {
  using R = RigAttitude;
  return {
      opt::scalar<R>("heel_deg", "Heel", "deg", -60.0, 60.0, "heel about X through the origin, + to leeward",
                     TT_REF(heel_deg)),
      opt::scalar<R>("leeway_deg", "Leeway", "deg", -20.0, 20.0, "leeway about Z", TT_REF(leeway_deg)),
  };
}

#undef TT_REF

}  // namespace

const opt::Table<SailPlan>& sail_plan_table() {
  static const opt::Table<SailPlan> t = make_plan();
  return t;
}
const opt::Table<MouldStation>& mould_station_table() {
  static const opt::Table<MouldStation> t = make_station();
  return t;
}
const opt::Table<LeechOffset>& leech_offset_table() {
  static const opt::Table<LeechOffset> t = make_leech_offset();
  return t;
}
const opt::Table<RigAttitude>& rig_attitude_table() {
  static const opt::Table<RigAttitude> t = make_attitude();
  return t;
}

}  // namespace telltale::geometry
