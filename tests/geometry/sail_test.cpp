// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.h"
#include "geometry/rig_examples.h"
#include "geometry/sail.h"

namespace tg = telltale::geometry;
using telltale::Vec3;
constexpr double kDeg = telltale::constants::kDegToRad;

namespace {
// Angle of the chord line at height v from +X in the horizontal plane [deg].
double chord_angle(const tg::MouldSurface& s, double v) {
  const Vec3 c = s.point(1, v) - s.point(0, v);
  return std::atan2(c.y(), c.x()) / kDeg;
}
bool mentions(const telltale::Validator& v, const std::string& text) {
  return v.message().find(text) != std::string::npos;
}
}  // namespace

// Round-off on metre-scale coordinates built from a few trig products.
constexpr double kTol = 1e-12;

TEST(PaperTest2Sail, PlanformMatchesValidationA3) {
  const tg::MouldSurface s(tg::paper_test2_sail());
  // validation A3: tack (0,0,1), vertical 10 m luff, foot chord 5 m, head chord 2 m.
  EXPECT_NEAR((s.point(0, 0) - Vec3(0, 0, 1)).norm(), 0.0, kTol);
  EXPECT_NEAR((s.point(0, 1) - Vec3(0, 0, 11)).norm(), 0.0, kTol);
  EXPECT_NEAR((s.point(1, 0) - s.point(0, 0)).norm(), 5.0, kTol);
  EXPECT_NEAR((s.point(1, 1) - s.point(0, 1)).norm(), 2.0, kTol);
  EXPECT_NEAR((s.point(1, 0.5) - s.point(0, 0.5)).norm(), 3.5, kTol);  // straight leech
  // Sheeting 13.5 deg at every height (no twist): 25 - 13.5 = 11.5 deg incidence.
  for (double v : {0.0, 0.5, 1.0}) EXPECT_NEAR(25.0 - chord_angle(s, v), 11.5, 1e-10);
  // Chords are horizontal and the luff is upstream of the leech (course along -X).
  EXPECT_NEAR(s.point(1, 0.3).z(), s.point(0, 0.3).z(), kTol);
  EXPECT_GT(s.point(1, 0.3).x(), s.point(0, 0.3).x());
}

TEST(PaperTest2Sail, CamberIsToLeewardWithTheRightDepth) {
  const tg::MouldSurface s(tg::paper_test2_sail());
  const double v = 0.4, c = s.chord_m(v);
  const Vec3 luff = s.point(0, v), leech = s.point(1, v);
  const Vec3 along = (leech - luff).normalized();
  const Vec3 lee = Vec3::UnitZ().cross(along);  // horizontal, +90 deg from the chord
  ASSERT_GT(lee.y(), 0.9);                      // leeward is +Y on port tack
  // Offset at the a=0.8 peak x/c = 0.5153 (validation B1) = f c = 0.125 c.
  const double u = tg::NacaA08MeanLine::max_camber_location();
  const Vec3 p = s.point(u, v);
  EXPECT_NEAR((p - luff).dot(along), u * c, 1e-12);
  EXPECT_NEAR((p - luff).dot(lee), 0.125 * c, 1e-12);
}

TEST(SailPlan, LuffLengthAndRakeGiveTheHeadPoint) {
  tg::SailPlan p = tg::paper_test2_sail();
  p.luff_input = tg::LuffInput::kLengthAndRake;
  p.luff_length_m = 12.0;
  p.luff_rake_deg = 5.0;
  const Vec3 head = tg::MouldSurface(p).point(0, 1);
  EXPECT_NEAR((head - Vec3(12 * std::sin(5 * kDeg), 0, 1 + 12 * std::cos(5 * kDeg))).norm(), 0.0, kTol);
}

TEST(SailPlan, LuffCurveBulgesForwardByItsMaxOffset) {
  tg::SailPlan p = tg::paper_test2_sail();
  p.luff_curve_m = 0.15;
  const tg::MouldSurface s(p);
  EXPECT_NEAR((s.point(0, 0.5) - Vec3(-0.15, 0, 6)).norm(), 0.0, kTol);  // vertical luff: forward = -X
  EXPECT_NEAR((s.point(0, 0) - Vec3(0, 0, 1)).norm(), 0.0, kTol);        // ends stay on the luff line
}

TEST(SailPlan, RoachIsThePerpendicularLeechOffset) {
  tg::SailPlan p = tg::paper_test2_sail();
  p.sheeting_angle_deg = 0.0;
  p.stations = {{0.0, 0.0, 0.5, 0.0}};  // flat, unsheeted: the sail is in the XZ plane
  p.roach_m = 0.4;
  const tg::MouldSurface s(p);
  const Vec3 clew(5, 0, 1), head_leech(2, 0, 11);
  const Vec3 e = (head_leech - clew).normalized();
  const Vec3 q = s.point(1, 0.5) - clew;  // parabolic shape peaks at v = 0.5
  EXPECT_NEAR((q - q.dot(e) * e).norm(), 0.4, kTol);
  EXPECT_NEAR((s.point(1, 0) - clew).norm(), 0.0, kTol);  // roach vanishes at clew and head
}

// Requirement: a leech given by points. The chord is the straight chord plus the roach plus
// the offsets, exactly at the points and monotone between them; no points change nothing.
TEST(SailPlan, LeechOffsetsAddToTheChordAtTheirHeights) {
  tg::SailPlan p = tg::paper_test2_sail();
  p.roach_m = 0.3;
  const tg::MouldSurface plain(p);
  p.leech_offsets = {{0.0, 0.0}, {0.3, -0.2}, {0.55, -0.25}, {1.0, 0.1}};  // a hollow leech
  const tg::MouldSurface s(p);
  for (const auto& o : p.leech_offsets)
    EXPECT_NEAR(s.chord_m(o.height_fraction), plain.chord_m(o.height_fraction) + o.offset_m, kTol);
  for (int k = 0; k <= 100; ++k) {  // PCHIP: between two points, within their offsets
    const double v = k / 100.0, extra = s.chord_m(v) - plain.chord_m(v);
    if (v > 0.3 && v < 0.55) {
      EXPECT_LE(extra, -0.2 + 1e-12);
      EXPECT_GE(extra, -0.25 - 1e-12);
    }
  }
  // The leech point is the chord's end along the (horizontal, sheeted) chord.
  EXPECT_NEAR((s.point(1, 0.3) - s.luff_point_boat_m(0.3)).norm(), s.chord_m(0.3), 1e-9);
  p.leech_offsets = {{0.5, 0.1}, {0.4, 0.0}};
  const telltale::Validator v = p.validate();
  EXPECT_TRUE(mentions(v, "leech_offsets[1].height_fraction = 0.4, violated constraint: > leech_offsets[0]"))
      << v.message();
}

// Requirement: the sailcut family is selectable in the sections: the mould's section at a
// station is Sailcut's profile with that station's depth, kleech and kluff.
TEST(SailPlan, SailcutFamilySectionsAreSailcutsProfile) {
  tg::SailPlan p = tg::paper_test2_sail();
  p.sheeting_angle_deg = 0.0;
  p.camber_family = tg::CamberFamily::kSailcut;
  p.stations = {
      {0.0, 0.02, 0.5, 0.0, 0.0, 0.0}, {0.4, 0.1, 0.5, 0.0, 0.04, 3.0}, {1.0, 0.12, 0.5, 0.0, 0.03, 5.0}};
  const tg::MouldSurface s(p);
  for (const auto& st : p.stations) {
    const double v = st.height_fraction;
    const tg::SailcutCamber line(st.camber_ratio, st.leech_factor, st.luff_factor);
    EXPECT_NEAR(s.draft_fraction(v), line.draft_fraction(), 1e-15);
    for (double u : {0.1, 0.3, 0.5, 0.9}) {
      // Unsheeted and untwisted: the depth is +Y, chord * z(u).
      EXPECT_NEAR(s.point(u, v).y(), s.chord_m(v) * line.z(u), kTol);
      EXPECT_NEAR(s.d_du(u, v).y(), s.chord_m(v) * line.slope(u), kTol);
    }
  }
  // Between stations the factors are monotone cubics too.
  EXPECT_GT(s.luff_factor(0.7), 3.0);
  EXPECT_LT(s.luff_factor(0.7), 5.0);
  p.stations[1].luff_factor = 30.0;
  EXPECT_TRUE(mentions(p.validate(), "stations[1].luff_factor = 30")) << p.validate().message();
}

TEST(SailPlan, TwistFollowsStationsMonotonically) {
  tg::SailPlan p = tg::paper_test2_sail();
  p.stations = {{0.0, 0.1, 0.5, 0.0}, {0.3, 0.12, 0.5, 4.0}, {0.7, 0.12, 0.5, 9.0}, {1.0, 0.08, 0.5, 15.0}};
  const tg::MouldSurface s(p);
  for (const auto& st : p.stations)
    EXPECT_NEAR(chord_angle(s, st.height_fraction), 13.5 + st.twist_deg, 1e-10);
  // PCHIP: between stations the twist stays within the neighbours (no overshoot) and
  // the camber plateau between two equal stations stays flat.
  double prev = -1e9;
  for (int k = 0; k <= 100; ++k) {
    const double t = s.twist_deg(k / 100.0);
    EXPECT_GE(t, prev - 1e-12);
    prev = t;
  }
  for (double v = 0.3; v <= 0.7; v += 0.05) EXPECT_NEAR(s.camber_ratio(v), 0.12, 1e-15);
}

TEST(RigAttitude, HeelToLeewardAndLeewayReduceIncidence) {
  tg::RigAttitude heel{20.0, 0.0};
  const tg::MouldSurface h(tg::paper_test2_sail(), heel);
  const Vec3 head = h.point(0, 1);  // (0,0,11) heeled 20 deg about X
  EXPECT_NEAR((head - Vec3(0, 11 * std::sin(20 * kDeg), 11 * std::cos(20 * kDeg))).norm(), 0.0, kTol);
  const tg::MouldSurface l(tg::paper_test2_sail(), {0.0, 4.0});
  EXPECT_NEAR(chord_angle(l, 0.0), 13.5 + 4.0, 1e-10);  // bow to windward: chord angle grows
}

TEST(Rig, SloopAndKetchAreDescribable) {
  const tg::Rig sloop = tg::masthead_sloop_rig();
  ASSERT_TRUE(sloop.validate().ok()) << sloop.validate().message();
  const auto s = sloop.mould_surfaces();
  ASSERT_EQ(s.size(), 2u);
  // Overlap: the genoa clew lies aft of the main's tack (mast), to leeward of the main.
  EXPECT_GT(s[1].point(1, 0).x(), s[0].point(0, 0).x() + 1.0);
  EXPECT_GT(s[1].point(1, 0).y(), s[0].point(0.3, 0).y());
  const tg::Rig ketch = tg::ketch_rig();
  ASSERT_TRUE(ketch.validate().ok()) << ketch.validate().message();
  const auto k = ketch.mould_surfaces();
  ASSERT_EQ(k.size(), 3u);
  EXPECT_GT(k[2].point(0, 0).x(), k[1].point(1, 0).x());  // mizzen luff aft of the main's clew
  tg::Rig heeled = sloop;
  heeled.attitude.heel_deg = 15.0;
  for (const auto& m : heeled.mould_surfaces()) EXPECT_GT(m.point(0, 1).y(), 0.0);
}

TEST(SailPlan, ValidationNamesFieldValueAndLimit) {
  tg::SailPlan p = tg::paper_test2_sail();
  p.foot_chord_m = -1.0;
  p.stations[1].height_fraction = 0.0;  // not increasing
  p.stations[2].camber_ratio = 0.5;
  const auto v = p.validate("main.");
  EXPECT_TRUE(mentions(v, "main.foot_chord_m = -1 m, violated constraint: 0.01 m <= main.foot_chord_m"));
  EXPECT_TRUE(mentions(v, "main.stations[1].height_fraction = 0"));
  EXPECT_TRUE(mentions(v, "main.stations[2].camber_ratio = 0.5"));
  EXPECT_THROW(tg::MouldSurface{p}, telltale::ValidationError);
  tg::SailPlan flat = tg::paper_test2_sail();
  flat.head_gff_m = Vec3(10, 0, 2);  // luff 84 deg from vertical
  EXPECT_TRUE(mentions(flat.validate(), "luff angle from vertical"));
  tg::SailPlan nan = tg::paper_test2_sail();
  nan.sheeting_angle_deg = NAN;
  EXPECT_TRUE(mentions(nan.validate(), "sheeting_angle_deg = nan"));
  EXPECT_TRUE(mentions(tg::RigAttitude{70, 0}.validate(), "heel_deg = 70 deg"));
  tg::SailPlan hollow = tg::paper_test2_sail();
  hollow.roach_m = -0.5;       // passes its range (>= -0.05 luff) ...
  hollow.foot_chord_m = 0.3;   // ... but on a 0.3 m / 0.05 m planform it turns
  hollow.head_chord_m = 0.05;  // the mid-height chord negative
  EXPECT_THROW(tg::MouldSurface{hollow}, telltale::ValidationError);
}

TEST(MonotoneCubic, InterpolatesWithoutOvershoot) {
  const tg::MonotoneCubic c({0.0, 0.3, 0.5, 1.0}, {0.0, 1.0, 1.0, 4.0});
  EXPECT_DOUBLE_EQ(c(0.3), 1.0);  // passes through the knots
  EXPECT_DOUBLE_EQ(c(1.0), 4.0);
  for (int k = 0; k <= 100; ++k) {  // monotone data -> monotone curve, flat between equal knots
    const double x = k / 100.0;
    EXPECT_LE(c(x), c(x + 0.01) + 1e-15);
    if (x >= 0.3 && x <= 0.5) {
      EXPECT_NEAR(c(x), 1.0, 1e-15);
    }
  }
  const tg::MonotoneCubic line({0.0, 1.0}, {2.0, 4.0});
  EXPECT_NEAR(line(0.25), 2.5, 1e-15);  // two knots: the straight line
  EXPECT_EQ(line(-1.0), 2.0);           // end values held outside
  EXPECT_EQ(line(3.0), 4.0);
}

// A rising, rounded foot and a gaff (geometry/sail.h): the edges of the (u, v) patch are the
// four edges of the sail, and a plain sail's mould is the one it was (bit for bit).
TEST(SailPlan, RisingFootAndGaffAreTheEdgesOfTheSail) {
  tg::SailPlan p = tg::paper_test2_sail();
  const tg::MouldSurface plain(p);
  p.clew_height_fraction = 0.1;  // the clew 1 m above the tack
  p.foot_round_m = 0.2;
  p.gaff_length_m = 3.0;
  p.gaff_angle_deg = 60.0;  // from the vertical luff: 30 deg above horizontal
  p.gaff_round_m = 0.15;
  p.stations = {{0.0, 0.1, 0.5, 0.0}, {1.3, 0.1, 0.5, 5.0}};  // up to the peak (1.15)
  EXPECT_FALSE(p.validate().ok());                            // a station above the peak's height fraction
  EXPECT_TRUE(mentions(p.validate(), "stations[1].height_fraction = 1.3, violated constraint: <= 1.15"));
  p.stations[1].height_fraction = 1.15;
  const tg::MouldSurface m(p);
  const Vec3 head = p.head_point_gff_m();
  const Vec3 peak = head + 3.0 * Vec3(std::sin(60 * kDeg), 0, std::cos(60 * kDeg));
  EXPECT_LT((p.peak_point_gff_m() - peak).norm(), kTol);
  EXPECT_NEAR(p.peak_height_fraction(), 1.0 + 1.5 / 10.0, kTol);  // 3 m at 30 deg: 1.5 m up
  // Corners: tack, clew (the leech end of the chord at 0.1, turned by the sheeting angle),
  // head, peak. The coordinates are built by a Newton inversion of the luff's height (1e-15)
  // and a 60-step bisection on the gaff (1e-18 of its parameter): 1e-9 m.
  constexpr double kCorner = 1e-9;
  const double th = m.chord_angle_deg(0.1) * kDeg;
  EXPECT_LT((m.point(0, 0) - p.tack_gff_m).norm(), kCorner);
  const Vec3 clew = p.tack_gff_m + Vec3(0, 0, 1.0) + m.chord_m(0.1) * Vec3(std::cos(th), std::sin(th), 0);
  EXPECT_LT((m.point(1, 0) - clew).norm(), kCorner);
  EXPECT_LT((m.point(0, 1) - head).norm(), kCorner);
  // The peak is the flat one turned about the vertical through the head by its chord angle.
  const double tp = m.chord_angle_deg(1.15) * kDeg;
  const Vec3 peak_turned =
      head + Vec3((peak - head).x() * std::cos(tp), (peak - head).x() * std::sin(tp), 1.5);
  EXPECT_LT((m.point(1, 1) - peak_turned).norm(), kCorner);
  // The foot: halfway along it, 0.2 m below the tack-clew line (the round's largest, at 0.5),
  // in the flat plane; the sheeting turns it about the vertical through the tack.
  const Vec3 mid_foot = m.point(0.5, 0);
  const Vec3 clew_flat = p.tack_gff_m + Vec3(m.chord_m(0.1), 0, 1.0);
  const Vec3 d = (clew_flat - p.tack_gff_m).normalized();
  const Vec3 below = Vec3(d.z(), 0, -d.x());
  const double foot_len = (clew_flat - p.tack_gff_m).norm();
  // Below the tack the chord is the tack's, moved down: the flat point's distance from the
  // luff is the horizontal distance, at the foot's chord angle.
  const Vec3 flat = p.tack_gff_m + 0.5 * foot_len * d + 0.2 * below;
  const Eigen::Vector2d f = m.flat_point(0.5, 0);
  EXPECT_NEAR(mid_foot.z(), flat.z(), 1e-9);
  EXPECT_NEAR(f.x(), flat.x() - p.tack_gff_m.x(), 1e-9);
  // The gaff: halfway along it, 0.15 m out from the head-peak line (its outward normal).
  const Vec3 g = (peak - head).normalized();
  const Vec3 out(-g.z(), 0, g.x());
  const Vec3 mid_gaff = head + 0.5 * (peak - head) + 0.15 * out;
  const Vec3 q = m.point(0.5, 1);
  // Above the head the chords turn about the vertical through the head: the horizontal
  // distance from it and the height are the flat point's.
  EXPECT_NEAR(q.z(), mid_gaff.z(), 1e-9);
  EXPECT_NEAR(std::hypot(q.x() - head.x(), q.y() - head.y()), mid_gaff.x() - head.x(), 1e-9);
  // The surface is regular: a normal everywhere, to windward.
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) {
      const Vec3 n = m.normal(i / 10.0, j / 10.0);
      ASSERT_TRUE(n.allFinite()) << i << " " << j;
    }
  EXPECT_LT(m.normal(0.5, 0.5).y(), 0.0);
  // Not rising: a level gaff with a round that dips its forward end.
  tg::SailPlan level = p;
  level.gaff_angle_deg = 90.0;
  level.gaff_round_m = -0.2;
  EXPECT_TRUE(mentions(level.validate("main."), "main.gaff_angle_deg = 90 deg, gaff_round_m = -0.2 m"));
  EXPECT_TRUE(mentions(level.validate("main."), "violated constraint: rises at least 0.0005 m"));
  // The defaults leave the plain sail exactly as it was.
  const tg::MouldSurface again(tg::paper_test2_sail());
  for (int i = 0; i <= 4; ++i)
    for (int j = 0; j <= 4; ++j) EXPECT_EQ(again.point(i / 4.0, j / 4.0), plain.point(i / 4.0, j / 4.0));
  EXPECT_TRUE(tg::paper_test2_sail().plain());
  EXPECT_FALSE(p.plain());
}
