// SPDX-License-Identifier: GPL-3.0-or-later
// Sailcut import (docs/sailcut-import.md): every example definition imports; Telltale's
// reading of Sailcut's formulas reproduces Sailcut's own 3-D export; the imported Telltale
// mould is compared with that export; bad definitions are refused by field, value, limit.
//
// The reference exports tests/io/data/sailcut/NAME.sailcut3d.txt are Sailcut 1.4.1's
// (Debian package `sailcut`) "File > Export 3D sail > to TXT sail" of NAME.saildef, made by
// tests/io/data/sailcut/make_reference_exports.sh (Sailcut's GUI driven under Xvfb).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "coupling/runner.h"
#include "geometry/sail.h"
#include "io/atomic_file.h"
#include "io/project.h"
#include "io/sailcut_import.h"

namespace fs = std::filesystem;
using namespace telltale;

namespace {

const fs::path kData = fs::path(TELLTALE_SOURCE_DIR) / "tests/io/data/sailcut";
const char* const kExamples[] = {"default-main",  "default-jib",    "default-genoa",
                                 "examples-main", "first-25.7-jib", "main2"};

// The points of a Sailcut TXT export ("#k <tab> x <tab> y <tab> z" under each panel side) [mm].
std::vector<Vec3> read_export(const fs::path& path) {
  std::ifstream in(path);
  std::vector<Vec3> pts;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '#') continue;
    std::istringstream is(line.substr(line.find_first_of(" \t")));
    double x, y, z;
    if (is >> x >> y >> z) pts.emplace_back(x, y, z);
  }
  return pts;
}

// Distance of q from Sailcut's surface as this reader evaluates it: at q's height y (the
// twist and the depth leave y alone), the flat x whose 3-D point is nearest q.
double distance_to_sailcut_mm(const io::SailcutSurface& s, const Vec3& q) {
  const io::SailcutSurface::Chord c = s.chord_at(q.y());
  const auto d = [&](double x) { return (c.point(x) - q).norm(); };
  const double lo0 = std::min(s.tack().x(), s.clew().x()) - 400.0;
  const double hi0 = std::max({s.clew().x(), s.peak().x(), s.head().x()}) + 400.0;
  double best = lo0, best_d = d(lo0);
  for (int k = 1; k <= 400; ++k) {
    const double x = lo0 + (hi0 - lo0) * k / 400.0;
    if (d(x) < best_d) best_d = d(x), best = x;
  }
  double lo = best - (hi0 - lo0) / 400.0, hi = best + (hi0 - lo0) / 400.0;
  for (int k = 0; k < 100; ++k) {
    const double a = lo + (hi - lo) / 3.0, b = hi - (hi - lo) / 3.0;
    if (d(a) < d(b))
      hi = b;
    else
      lo = a;
  }
  return d(0.5 * (lo + hi));
}

double rms(const std::vector<double>& e) {
  double s = 0.0;
  for (double x : e) s += x * x;
  return std::sqrt(s / static_cast<double>(e.size()));
}

}  // namespace

TEST(SailcutImport, EveryExampleImports) {
  for (const char* name : kExamples) {
    SCOPED_TRACE(name);
    const io::SailcutDefinition def = io::read_saildef(kData / (std::string(name) + ".saildef"));
    const io::SailcutImport imp = io::import_sailcut(def);
    for (const std::string& note : imp.notes) std::printf("%s: note: %s\n", name, note.c_str());
    EXPECT_NO_THROW(geometry::MouldSurface(imp.sail.plan));
    const io::Project p = io::project_with_sail(imp);
    EXPECT_TRUE(io::validate_project(p).ok());
    // The luff is Sailcut's: the head point is the tack plus the luff length along the luff.
    const Vec3 luff = imp.sail.plan.head_point_gff_m() - imp.sail.plan.tack_gff_m;
    EXPECT_NEAR(luff.norm(), def.luff_l / 1000.0, 1e-9);  // metres from mm: round-off only
    // A project file round trip keeps the sail.
    const io::LoadedProject back = io::project_from_json_text(io::project_to_json(p).dump(), name);
    EXPECT_EQ(io::project_to_json(back.project), io::project_to_json(p));
  }
}

TEST(SailcutImport, ReaderReproducesSailcutsOwnExport) {
  for (const char* name : kExamples) {
    SCOPED_TRACE(name);
    const io::SailcutSurface s(io::read_saildef(kData / (std::string(name) + ".saildef")));
    const std::vector<Vec3> pts = read_export(kData / (std::string(name) + ".sailcut3d.txt"));
    ASSERT_GT(pts.size(), 300u);
    std::vector<double> e;
    for (const Vec3& q : pts) e.push_back(distance_to_sailcut_mm(s, q));
    const double r = rms(e);
    std::printf("%s: Sailcut formulas vs Sailcut export: RMS %.4f mm, max %.4f mm over %zu points\n", name, r,
                *std::max_element(e.begin(), e.end()), pts.size());
    // 0.25 mm: the export's six significant digits (0.05 mm on a 12 m sail) and, on
    // examples-main, its 150 mm level gaff that Sailcut lifts by 1 mm, where the head corner
    // differs by 2 mm at one point; every other sail is under 0.05 mm RMS.
    EXPECT_LT(r, 0.25);
  }
}

namespace {

// The mould as the import made it before the leech by points: foot, head and a parabolic
// roach fitted by least squares to Sailcut's chord over the luff (to measure each step).
geometry::SailPlan with_fitted_chord(geometry::SailPlan plan, const io::SailcutSurface& sc) {
  constexpr int kSamples = 101;
  Eigen::MatrixXd A(kSamples, 3);
  Eigen::VectorXd c(kSamples);
  for (int k = 0; k < kSamples; ++k) {
    const double v = k / double(kSamples - 1);
    const Vec3 l = sc.luff_point(v);
    A.row(k) << 1.0 - v, v, 4.0 * v * (1.0 - v);
    c(k) = (sc.leech_x(l.y()) - l.x()) / 1000.0;
  }
  Eigen::Vector3d coef = A.colPivHouseholderQr().solve(c);
  if (coef(1) < 0.01) {  // a pointed head keeps 10 mm
    Eigen::MatrixXd A2(kSamples, 2);
    A2 << A.col(0), A.col(2);
    const Eigen::Vector2d c2 = A2.colPivHouseholderQr().solve(c - 0.01 * A.col(1));
    coef = Eigen::Vector3d(c2(0), 0.01, c2(1));
  }
  plan.foot_chord_m = coef(0);
  plan.head_chord_m = coef(1);
  plan.leech_offsets.clear();
  const Vec3 leech = (plan.head_point_gff_m() + plan.head_chord_m * Vec3::UnitX()) -
                     (plan.tack_gff_m + plan.foot_chord_m * Vec3::UnitX());
  plan.roach_m = coef(2) * std::max(leech.normalized().cross(Vec3::UnitX()).norm(), 0.2);
  return plan;
}

struct MouldDistances {
  double all_rms, band_rms, luff_max;
  size_t all, band, luff;
};

// Closest-point distances of Sailcut's exported points to a Telltale mould: all points, the
// band between the higher of tack and clew and the head, and the points on Sailcut's luff.
MouldDistances distances(const io::SailcutSurface& s, const geometry::MouldSurface& m,
                         const std::vector<Vec3>& pts) {
  std::vector<double> all, band, luff;
  const double y_lo = std::max(s.tack().y(), s.clew().y()), y_hi = s.head().y();
  for (const Vec3& q : pts) {
    const double d_mm = geometry::project(m, io::sailcut_to_gff_m(q)).distance_m * 1000.0;
    all.push_back(d_mm);
    if (q.y() > y_lo && q.y() < y_hi) band.push_back(d_mm);
    const io::SailcutSurface::Chord c = s.chord_at(q.y());
    if (q.y() > s.tack().y() && q.y() < y_hi && (c.point(c.x_fwd) - q).norm() < 0.1) luff.push_back(d_mm);
  }
  return {rms(all),   rms(band),   luff.empty() ? 0.0 : *std::max_element(luff.begin(), luff.end()),
          all.size(), band.size(), luff.size()};
}

}  // namespace

// The imported Telltale mould against Sailcut's export, by closest-point distance. Along
// the luff the two are the same curve (tack, head, luff round and the twist's pivot map
// field by field): within 1 mm. The camber family is Sailcut's profile, the leech is
// Sailcut's chord by points, the foot rises to the clew with Sailcut's round and the gaff is
// Sailcut's (docs/sailcut-import.md); what is left is the monotone cubics between the 12
// stations and the 64 leech points. Each step is printed (the parabolic family and a fitted
// roach, as the import was first written; the sailcut family with that roach; both, with
// the foot and gaff), over the band between the higher of tack and clew and the head and
// over the whole sail.
TEST(SailcutImport, ImportedMouldAgainstSailcutsExport) {
  for (const char* name : kExamples) {
    SCOPED_TRACE(name);
    const io::SailcutDefinition def = io::read_saildef(kData / (std::string(name) + ".saildef"));
    const io::SailcutSurface s(def);
    const geometry::SailPlan plan = io::import_sailcut(def).sail.plan;
    const std::vector<Vec3> pts = read_export(kData / (std::string(name) + ".sailcut3d.txt"));
    geometry::SailPlan first = with_fitted_chord(plan, s);
    first.camber_family = geometry::CamberFamily::kParabolic;  // the station drafts are Sailcut's
    const MouldDistances d0 = distances(s, geometry::MouldSurface(first), pts);
    const MouldDistances d1 = distances(s, geometry::MouldSurface(with_fitted_chord(plan, s)), pts);
    const MouldDistances d = distances(s, geometry::MouldSurface(plan), pts);
    std::printf(
        "%s: imported mould vs Sailcut export, RMS over the band (%zu points) / all (%zu points): "
        "parabolic + fitted roach %.2f / %.2f mm, sailcut family + fitted roach %.2f / %.2f mm, "
        "sailcut family + leech by points %.2f / %.2f mm; luff max %.3f mm (%zu points)\n",
        name, d.band, d.all, d0.band_rms, d0.all_rms, d1.band_rms, d1.all_rms, d.band_rms, d.all_rms,
        d.luff_max, d.luff);
    ASSERT_GT(d.luff, 5u);
    EXPECT_LT(d.luff_max, 1.0);
    // Each step brings the mould closer: Sailcut's profile (8.5-12.5 mm to 0.57-5.6 mm), then
    // the leech by points, the foot and the gaff (to 0.22-0.73 mm, measured;
    // docs/sailcut-import.md).
    EXPECT_LT(d1.band_rms, d0.band_rms);
    EXPECT_LT(d.band_rms, d1.band_rms);
    // The requirement, 1 mm RMS, on every example: over the band and over the whole sail
    // (the rising foot with its round, the gaff and the head corner included).
    EXPECT_LT(d.band_rms, 1.0);
    EXPECT_LT(d.all_rms, 1.0);
  }
}

TEST(SailcutImport, RefusesBadDefinitionsByFieldValueAndLimit) {
  const std::string good = io::read_file(kData / "default-main.saildef");
  const auto refusal = [](const std::string& text) {
    try {
      io::parse_saildef(text, "x.saildef");
    } catch (const ValidationError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const size_t at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return t.replace(at, from.size(), to);
  };
  EXPECT_NE(refusal(with(R"(value="6250" name="luffL")", R"(value="-5" name="luffL")"))
                .find("x.saildef: luffL = -5 mm, violated constraint: 100 mm <= luffL <= 200000 mm"),
            std::string::npos);
  EXPECT_NE(refusal(with(R"(<real value="6250" name="luffL"/>)", "")).find("luffL missing"),
            std::string::npos);
  EXPECT_NE(refusal(with(R"(value="6250" name="luffL")", R"(value="6m" name="luffL")"))
                .find("luffL = \"6m\", violated constraint: a number"),
            std::string::npos);
  EXPECT_NE(refusal(with("MAINSAIL", "WING")).find("sailType = \"WING\""), std::string::npos);
  EXPECT_NE(refusal(with("MAINSAIL", "SPINNAKER")).find("one of MAINSAIL, JIB, WING"), std::string::npos);
  EXPECT_NE(refusal(with(R"(value="0.1" name="depth")", R"(value="0.5" name="depth")"))
                .find("mould.profile[2].depth = 0.5"),
            std::string::npos);
  EXPECT_NE(refusal(with(R"(value="8220" name="leechL")", R"(value="20000" name="leechL")")).find("no clew"),
            std::string::npos);
  EXPECT_NE(refusal("{\"format\": \"telltale-project\"}").find("not a Sailcut sail definition"),
            std::string::npos);
}

// An imported sail runs through the coupled solver (a few steps on coarse grids).
// The imported sail on a coarse grid (12 chordwise panels, 6 x 6 structure intervals),
// relaxed from step 3, five steps: enough for the membrane to take the load, cheap enough
// for the sanitizer pass.
namespace {
coupling::RunSummary run_coarse_coupled(io::Project p, int span_panels) {
  coupling::Case& c = p.analysis;
  c.sails[0].aero_chord_panels = 12;
  c.sails[0].aero_span_panels = span_panels;
  c.sails[0].structure_grid.intervals_u = 6;
  c.sails[0].structure_grid.intervals_v = 6;
  c.coupling.relaxation_start_step = 3;
  c.coupling.max_steps = 5;
  coupling::Runner r(c);
  return r.run();
}
}  // namespace

TEST(SailcutImport, ImportedSailRunsCoupled) {
  io::Project p = io::project_with_sail(io::import_sailcut(io::read_saildef(kData / "default-jib.saildef")));
  p.analysis.sails[0].membrane.constraints.fixed_nodes = {{6, 0}};  // the clew on the coarser grid
  const coupling::RunSummary s = run_coarse_coupled(std::move(p), 6);
  ASSERT_NE(s.termination, Termination::kDiverged) << s.message;
  ASSERT_EQ(s.steps, 5);
  EXPECT_EQ(s.history[4].phase, coupling::Phase::kCoupled);
  EXPECT_GT(s.history[4].max_deflection_m, 0.0);  // the membrane took the load
  // Port tack, the sail sheeted to leeward (+Y): the lift pushes the sail to leeward.
  EXPECT_GT(s.history[4].total.force_gff_N.y(), 0.0);
}

// An imported gaff main (four corners, the foot rising 69 mm to the clew with a 150 mm round,
// a 2.5 m gaff with its round) runs through the coupled solver: the lattice and the membrane
// are meshed on the four-cornered patch, and every step's numbers are finite.
TEST(SailcutImport, ImportedGaffMainRunsCoupled) {
  const io::SailcutImport imp = io::import_sailcut(io::read_saildef(kData / "default-main.saildef"));
  ASSERT_GT(imp.sail.plan.gaff_length_m, 2.0);
  ASSERT_GT(imp.sail.plan.clew_height_fraction, 0.0);
  const coupling::RunSummary s = run_coarse_coupled(io::project_with_sail(imp), 8);
  ASSERT_NE(s.termination, Termination::kDiverged) << s.message;
  ASSERT_EQ(s.steps, 5);
  for (const auto& h : s.history) {
    EXPECT_TRUE(h.total.force_gff_N.allFinite());
    EXPECT_TRUE(std::isfinite(h.max_deflection_m));
  }
  EXPECT_EQ(s.history[4].phase, coupling::Phase::kCoupled);
  EXPECT_GT(s.history[4].max_deflection_m, 0.0);       // the membrane took the load
  EXPECT_GT(s.history[4].total.force_gff_N.y(), 0.0);  // port tack: lift to leeward
}
