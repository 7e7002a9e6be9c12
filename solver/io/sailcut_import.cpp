// SPDX-License-Identifier: GPL-3.0-or-later
// Sailcut `.saildef` reader and its mapping to a Telltale sail (docs/sailcut-import.md).
#include "io/sailcut_import.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <regex>
#include <sstream>

#include "core/constants.h"
#include "core/validation.h"
#include "geometry/camber.h"
#include "geometry/sail_table.h"
#include "io/atomic_file.h"

namespace telltale::io {
namespace {

constexpr double kDeg = constants::kDegToRad;
constexpr double kPi = constants::kPi;

std::string fmt(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

// The tags of a .saildef that carry a value: <real|int|enumSailType|enumSailCut|string
// value="..." name="..."/>, and the profile each is in (-1 outside CProfile).
struct RawField {
  std::string kind, value;
  int profile = -1;
};

std::map<std::string, RawField> scan_fields(const std::string& text, const std::string& source,
                                            Validator& v) {
  std::map<std::string, RawField> out;
  const std::regex tag(R"(<\s*(/?)\s*([A-Za-z_][A-Za-z0-9_]*)([^>]*)>)");
  const std::regex attr(R"re(([A-Za-z_]+)\s*=\s*"([^"]*)")re");
  int profile = -1;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), tag); it != std::sregex_iterator(); ++it) {
    const std::smatch& m = *it;
    const bool closing = m[1].length() > 0;
    const std::string kind = m[2].str();
    const std::string rest = m[3].str();
    std::map<std::string, std::string> a;
    for (auto at = std::sregex_iterator(rest.begin(), rest.end(), attr); at != std::sregex_iterator(); ++at)
      a[(*at)[1].str()] = (*at)[2].str();
    if (kind == "CProfile") {
      if (closing) {
        profile = -1;
      } else {
        const std::string n = a.count("name") ? a["name"] : "";
        profile = (n == "0" || n == "1" || n == "2") ? std::stoi(n) : -2;
        v.require(profile >= 0,
                  source + ": mould.profile name = \"" + n + "\", violated constraint: 0, 1 or 2");
      }
      continue;
    }
    if (closing || !a.count("value") || !a.count("name")) continue;
    if (kind != "real" && kind != "int" && kind != "string" && kind.rfind("enum", 0) != 0) continue;
    std::string key = a["name"];
    if (profile >= 0) key = "mould.profile[" + std::to_string(profile) + "]." + key;
    if (profile == -2) continue;
    out[key] = RawField{kind, a["value"], profile};
  }
  return out;
}

class Fields {
 public:
  Fields(std::map<std::string, RawField> f, std::string source, Validator& v)
      : f_(std::move(f)), src_(std::move(source)), v_(v) {}

  double real(const std::string& key, double lo, double hi, const std::string& unit) {
    const auto it = f_.find(key);
    if (it == f_.end()) {
      v_.require(false, src_ + ": " + key + " missing (a number in " + fmt(lo) + unit + " .. " + fmt(hi) +
                            unit + ")");
      return lo;
    }
    double x = 0.0;
    size_t used = 0;
    try {
      x = std::stod(it->second.value, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != it->second.value.size()) {
      v_.require(false, src_ + ": " + key + " = \"" + it->second.value + "\", violated constraint: a number");
      return lo;
    }
    Validator t;
    t.in_range(key, x, lo, hi, unit);
    for (const std::string& m : t.problems()) v_.require(false, src_ + ": " + m);
    return x;
  }
  int integer(const std::string& key, int lo, int hi, const std::string& unit) {
    const double x = real(key, lo, hi, unit);
    if (std::isfinite(x) && x != std::round(x))
      v_.require(false, src_ + ": " + key + " = " + fmt(x) + ", violated constraint: an integer");
    return static_cast<int>(std::lround(std::clamp(x, double(lo), double(hi))));
  }
  std::string text(const std::string& key, const std::vector<std::string>& allowed,
                   const std::string& fallback) {
    const auto it = f_.find(key);
    if (it == f_.end()) {
      if (fallback.empty()) v_.require(false, src_ + ": " + key + " missing");
      return fallback;
    }
    if (allowed.empty()) return it->second.value;
    if (std::find(allowed.begin(), allowed.end(), it->second.value) == allowed.end()) {
      std::string list;
      for (const auto& s : allowed) list += (list.empty() ? "" : ", ") + s;
      v_.require(false,
                 src_ + ": " + key + " = \"" + it->second.value + "\", violated constraint: one of " + list);
    }
    return it->second.value;
  }

 private:
  std::map<std::string, RawField> f_;
  std::string src_;
  Validator& v_;
};

// Rotation about the z axis (Sailcut's frame), as Sailcut's CMatrix::rot3d(2, a).
Vec3 rot_z(double a, const Vec3& v) {
  return Vec3(v.x() * std::cos(a) - v.y() * std::sin(a), v.x() * std::sin(a) + v.y() * std::cos(a), v.z());
}

// Point of an edge curve: straight from a to b, plus round r * RoundP(s, rp) along `out`.
struct Edge {
  Vec3 a, b, out;
  double r;
  int rp;
  Vec3 at(double s) const { return a + s * (b - a) + r * geometry::edge_round(s, rp / 100.0) * out; }
  // The point of the curve at height y (y between the ends' heights), by bisection on s.
  double x_at_height(double y) const {
    double lo = 0.0, hi = 1.0;
    const bool up = b.y() > a.y();
    for (int k = 0; k < 80; ++k) {
      const double mid = 0.5 * (lo + hi);
      ((at(mid).y() < y) == up ? lo : hi) = mid;
    }
    return at(0.5 * (lo + hi)).x();
  }
};

Edge make_edge(const Vec3& a, const Vec3& b, double r, int rp, double turn) {
  return Edge{a, b, rot_z(turn, (b - a).normalized()), r, rp};
}

// Sailcut's profile, the one definition in the geometry (geometry::SailcutCamber).
double raw_profile(const SailcutProfile& p, double x) {
  return geometry::SailcutCamber::raw(p.kleech, p.kluff, x);
}
double raw_max_x(const SailcutProfile& p) {
  return geometry::SailcutCamber::raw_max_x(p.kleech, p.kluff);
}

}  // namespace

SailcutDefinition parse_saildef(const std::string& text, const std::string& source) {
  Validator v;
  v.require(text.find("CSailDef") != std::string::npos,
            source + ": no <CSailDef> element: not a Sailcut sail definition (.saildef)");
  v.throw_if_any();
  Fields f(scan_fields(text, source, v), source, v);
  SailcutDefinition d;
  // Limits: a sail of 0.1 m to 200 m (Telltale's sail-plan box), rounds within a quarter
  // of their edge (Sailcut draws any; beyond that the edge folds back), the luff within
  // 45 deg of vertical (Telltale's mould), Sailcut's own profile ranges.
  constexpr double kMinL = 100.0, kMaxL = 200000.0;
  d.sail_type = f.text("sailType", {"MAINSAIL", "JIB", "WING"}, "");
  d.sail_cut =
      f.text("sailCut", {"CROSS", "TWIST", "HORIZONTAL", "VERTICAL", "RADIAL", "MITRE", "MITRE2"}, "CROSS");
  d.sail_id = f.text("sailID", {}, "sailcut");
  v.require(d.sail_type != "WING",
            source +
                ": sailType = \"WING\", violated constraint: MAINSAIL or JIB (a wing is a symmetric "
                "section, not a membrane sail)");
  if (d.sail_type == "JIB") {
    d.fore_i = f.real("foreI", kMinL, kMaxL, " mm");
    d.fore_j = f.real("foreJ", kMinL, kMaxL, " mm");
  } else {
    d.tack_x = f.real("tackX", -kMaxL, kMaxL, " mm");
  }
  d.tack_y = f.real("tackY", 0.0, kMaxL, " mm");
  d.luff_l = f.real("luffL", kMinL, kMaxL, " mm");
  d.foot_l = f.real("footL", kMinL, kMaxL, " mm");
  d.leech_l = f.real("leechL", kMinL, kMaxL, " mm");
  d.gaff_l = f.real("gaffL", 0.0, kMaxL, " mm");
  d.gaff_deg = f.real("gaffDeg", 0.0, 180.0, " deg");
  if (d.sail_type != "JIB") {
    const double lim = d.luff_l * std::sin(45.0 * kDeg);
    d.rake = f.real("rake", -lim, lim, " mm");
  }
  d.luff_r = f.real("luffR", -0.1 * d.luff_l, 0.1 * d.luff_l, " mm");
  d.foot_r = f.real("footR", -0.25 * d.foot_l, 0.25 * d.foot_l, " mm");
  d.leech_r = f.real("leechR", -0.25 * d.leech_l, 0.25 * d.leech_l, " mm");
  d.gaff_r = f.real("gaffR", -0.25 * std::max(d.gaff_l, 1.0), 0.25 * std::max(d.gaff_l, 1.0), " mm");
  d.luff_rp = f.integer("luffRP", 1, 99, " %");
  d.foot_rp = f.integer("footRP", 1, 99, " %");
  d.leech_rp = f.integer("leechRP", 1, 99, " %");
  d.gaff_rp = f.integer("gaffRP", 1, 99, " %");
  d.twist_deg = f.real("twistDeg", -60.0, 60.0, " deg");
  d.sheet_deg = f.real("sheetDeg", -45.0, 60.0, " deg");
  d.vertpos = f.integer("vertpos", 1, 99, " %");
  for (int k = 0; k < 3; ++k) {
    const std::string p = "mould.profile[" + std::to_string(k) + "].";
    d.profiles[k].depth = f.real(p + "depth", 0.0, geometry::kMaxCamberRatio, "");
    d.profiles[k].kleech = f.real(p + "kleech", 0.0, 1.0, "");
    d.profiles[k].kluff = f.real(p + "kluff", 0.0, 20.0, "");
  }
  v.throw_if_any();
  // The corners must close: the tack-peak diagonal, the foot and the leech make a triangle.
  const SailcutSurface s(d);
  const double diag = (s.peak() - s.tack()).norm();
  v.require(d.foot_l + d.leech_l > diag * (1.0 + 1e-9) && d.foot_l + diag > d.leech_l * (1.0 + 1e-9) &&
                d.leech_l + diag > d.foot_l * (1.0 + 1e-9),
            source + ": footL = " + fmt(d.foot_l) + " mm, leechL = " + fmt(d.leech_l) +
                " mm and the tack-to-peak diagonal " + fmt(diag) +
                " mm, violated constraint: each shorter than the other two together (no clew)");
  v.require(s.peak().y() > s.tack().y(), source + ": the peak is not above the tack (check gaffDeg = " +
                                             fmt(d.gaff_deg) + " deg and gaffL = " + fmt(d.gaff_l) + " mm)");
  v.throw_if_any();
  return d;
}

SailcutDefinition read_saildef(const std::filesystem::path& path) {
  return parse_saildef(read_file(path), path.string());
}

SailcutSurface::SailcutSurface(const SailcutDefinition& def) : def_(def) {
  // Corners as Sailcut's CSailWorker constructor computes them.
  if (def_.sail_type == "JIB") {
    const double headstay = std::hypot(def_.fore_i, def_.fore_j);
    def_.rake = def_.fore_j * def_.luff_l / headstay;  // the luff along the forestay
    tack_ = Vec3(def_.tack_y * def_.fore_j / def_.fore_i, def_.tack_y, 0.0);
    def_.gaff_r = 0.0;
    def_.gaff_rp = 50;
    def_.gaff_deg = std::atan2(def_.fore_i, def_.fore_j) / kDeg - 10.0;
  } else {
    tack_ = Vec3(def_.tack_x, def_.tack_y, 0.0);
  }
  head_ = tack_ +
          Vec3(def_.rake, std::sqrt(std::max(0.0, def_.luff_l * def_.luff_l - def_.rake * def_.rake)), 0.0);
  peak_ =
      head_ + rot_z(-std::asin(def_.rake / def_.luff_l) - def_.gaff_deg * kDeg, Vec3(0.0, def_.gaff_l, 0.0));
  if (std::abs(peak_.y() - head_.y()) < 1.0) peak_.y() = head_.y() + 1.0;  // Sailcut's guard, a level gaff
  const double bb = std::atan2(peak_.y() - tack_.y(), peak_.x() - tack_.x());
  const double b = (peak_ - tack_).norm();
  // Angle at the tack opposite the leech (law of cosines; Sailcut's Atriangle).
  const double cos_a =
      (b * b + def_.foot_l * def_.foot_l - def_.leech_l * def_.leech_l) / (2.0 * b * def_.foot_l);
  const double aa = std::acos(std::clamp(cos_a, -1.0, 1.0));
  clew_ = tack_ + rot_z(bb - aa, Vec3(def_.foot_l, 0.0, 0.0));
}

Vec3 SailcutSurface::luff_point(double s) const {
  return make_edge(tack_, head_, def_.luff_r, def_.luff_rp, kPi / 2).at(s);
}

double SailcutSurface::luff_x(double y) const {
  if (y <= tack_.y()) return tack_.x();
  if (y < head_.y()) return make_edge(tack_, head_, def_.luff_r, def_.luff_rp, kPi / 2).x_at_height(y);
  if (y == head_.y()) return head_.x();
  if (y < peak_.y()) return make_edge(head_, peak_, def_.gaff_r, def_.gaff_rp, kPi / 2).x_at_height(y);
  return peak_.x();
}

SailcutSurface::Chord SailcutSurface::chord_at(double y) const {
  Chord c;
  c.y = y;
  c.x_fwd = luff_x(y);
  c.length = std::abs(leech_x(y) - c.x_fwd);
  c.profile = profile_at((y - tack_.y()) / (peak_.y() - tack_.y()));
  c.twist_deg = twist_deg_at(y);
  c.z_max = raw_profile(c.profile, raw_max_x(c.profile));
  c.pivot_x = y >= head_.y() ? head_.x() : (y <= tack_.y() ? tack_.x() : c.x_fwd);
  return c;
}

Vec3 SailcutSurface::Chord::point(double x) const {
  double z = 0.0;
  const double pos =
      length >= 1.0 ? std::abs(x - x_fwd) / length : 0.0;  // Sailcut: a chord under 1 mm is flat
  if (pos > 0.0 && pos < 1.0 && profile.depth > 0.0)
    z = length * profile.depth * raw_profile(profile, pos) / z_max;
  const double t = twist_deg * kDeg;
  const double dx = x - pivot_x;
  return Vec3(pivot_x + dx * std::cos(t) - z * std::sin(t), y, dx * std::sin(t) + z * std::cos(t));
}

Vec3 SailcutSurface::mould_point(double x, double y) const {
  return chord_at(y).point(x);
}

double SailcutSurface::leech_x(double y) const {
  if (y <= clew_.y()) return clew_.x();
  if (y >= peak_.y()) return peak_.x();
  return make_edge(clew_, peak_, def_.leech_r, def_.leech_rp, -kPi / 2).x_at_height(y);
}

SailcutProfile SailcutSurface::profile_at(double h) const {
  const auto& p = def_.profiles;
  const double pv = def_.vertpos / 100.0;
  const auto lin = [](double a, double b, double t) { return a + (b - a) * t; };
  if (h <= 0.0) return {std::max(0.0, lin(p[0].depth, p[1].depth, h / pv)), p[0].kleech, p[0].kluff};
  if (h < pv) {
    const double hr = h / pv;
    return {std::max(0.0, lin(p[0].depth, p[1].depth, 1.0 - (1.0 - hr) * (1.0 - hr))),
            lin(p[0].kleech, p[1].kleech, hr), lin(p[0].kluff, p[1].kluff, hr)};
  }
  if (h < 1.0) {
    const double hr = (h - pv) / (1.0 - pv);
    return {std::max(0.0, lin(p[1].depth, p[2].depth, hr * hr)), lin(p[1].kleech, p[2].kleech, hr),
            lin(p[1].kluff, p[2].kluff, hr)};
  }
  return p[2];
}

double SailcutSurface::twist_deg_at(double y) const {
  const double h = std::clamp((y - clew_.y()) / (peak_.y() - clew_.y()), 0.0, 1.0);
  return h * def_.twist_deg + def_.sheet_deg;
}

double SailcutSurface::profile_z(const SailcutProfile& p, double x) {
  if (x <= 0.0 || x >= 1.0 || p.depth <= 0.0) return 0.0;
  return p.depth * raw_profile(p, x) / raw_profile(p, raw_max_x(p));
}

double SailcutSurface::profile_draft(const SailcutProfile& p) {
  return raw_max_x(p);
}

Vec3 sailcut_to_gff_m(const Vec3& p) {
  return Vec3(p.x(), p.z(), p.y()) / 1000.0;
}

namespace {

// The luff fraction whose luff point is at height y (bisection; the luff rises).
double luff_fraction_at_height(const SailcutSurface& sc, double y) {
  double lo = 0.0, hi = 1.0;
  for (int k = 0; k < 80; ++k) {
    const double mid = 0.5 * (lo + hi);
    (sc.luff_point(mid).y() < y ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// n height fractions from `lo` to `hi`, evenly between the knots (where Sailcut's chord,
// twist or profile factors change slope: the clew's height, the middle profile's height, the
// head under a gaff), with a point just above each knot too, so that the monotone cubic
// through them (which has no kink) rounds a kink only over that short interval. Each stretch
// gets its share of the remaining intervals by length, at least one.
std::vector<double> luff_fractions(int n, std::vector<double> knots, double lo, double hi) {
  constexpr double kJustAbove = 0.002;  // of the luff's height: 12-25 mm on these sails
  std::vector<double> b{lo};
  std::sort(knots.begin(), knots.end());
  for (size_t i = 0; i < knots.size(); ++i) {
    const double k = knots[i];
    if (k > b.back() + 1e-6 && k < hi - 1e-6) b.push_back(k);
    // The point just above, unless the next knot is as close (a station is worth more there).
    const double next = i + 1 < knots.size() ? knots[i + 1] : hi;
    const double above = k + kJustAbove;
    if (next > k + 3.0 * kJustAbove && above > b.back() + 1e-6) b.push_back(above);
  }
  b.push_back(hi);
  const int stretches = static_cast<int>(b.size()) - 1;
  std::vector<int> count(stretches, 1);
  for (int left = n - 1 - stretches; left > 0; --left) {  // the longest intervals get one more
    int best = 0;
    for (int i = 1; i < stretches; ++i)
      if ((b[i + 1] - b[i]) / count[i] > (b[best + 1] - b[best]) / count[best]) best = i;
    ++count[best];
  }
  std::vector<double> v;
  for (int i = 0; i < stretches; ++i)
    for (int k = 0; k < count[i]; ++k) v.push_back(b[i] + (b[i + 1] - b[i]) * k / count[i]);
  v.push_back(hi);
  return v;
}

}  // namespace

SailcutImport import_sailcut(const SailcutDefinition& def) {
  const SailcutSurface sc(def);
  SailcutImport out;
  geometry::SailPlan& plan = out.sail.plan;
  plan.name = def.sail_id.substr(0, coupling::kMaxSailNameBytes);
  if (!coupling::sail_name_problem(plan.name).empty()) plan.name = "sailcut";
  plan.luff_input = geometry::LuffInput::kHeadPoint;
  plan.tack_gff_m = sailcut_to_gff_m(sc.tack());
  plan.head_gff_m = sailcut_to_gff_m(sc.head());
  // Telltale's luff curve is the parabola 4 v (1 - v) perpendicular to the luff, forward:
  // Sailcut's RoundP at 50 %, and its luff round is laid off forward too.
  const SailcutDefinition& d = def;
  plan.luff_curve_m = d.luff_r / 1000.0;
  if (d.luff_rp != 50 && d.luff_r != 0.0)
    out.notes.push_back("luffRP = " + std::to_string(d.luff_rp) +
                        " %: the luff round is put at mid-luff (Telltale's luff curve is a parabola)");

  // The foot: from the tack up to the clew (the clew ends the chord at its height), with
  // Sailcut's round below the tack-clew line.
  if (sc.clew().y() > sc.tack().y() + 1e-6)
    plan.clew_height_fraction = luff_fraction_at_height(sc, sc.clew().y());
  else if (sc.clew().y() < sc.tack().y() - 1.0)
    out.notes.push_back("the clew is below the tack (" + fmt((sc.tack().y() - sc.clew().y()) / 1000.0) +
                        " m): the foot is made to rise from the clew's level at the tack");
  plan.foot_round_m = d.foot_r / 1000.0;
  plan.foot_round_position = d.foot_rp / 100.0;
  // The gaff: Sailcut's head to peak (a 1 mm jib "gaff" and any under 10 mm make a pointed
  // head instead), its round for a mainsail (Sailcut gives a jib none).
  const Vec3 gaff = sc.peak() - sc.head(), luff = sc.head() - sc.tack();
  const bool has_gaff = gaff.norm() >= 10.0;
  if (has_gaff) {
    plan.gaff_length_m = gaff.norm() / 1000.0;
    plan.gaff_angle_deg = (std::atan2(gaff.x(), gaff.y()) - std::atan2(luff.x(), luff.y())) / kDeg;
    plan.gaff_round_m = d.sail_type == "JIB" ? 0.0 : d.gaff_r / 1000.0;
    plan.gaff_round_position = d.gaff_rp / 100.0;
  }
  const double top = plan.peak_height_fraction();
  const double luff_height = sc.head().y() - sc.tack().y();
  // The height of the chord at height fraction w: the luff point's up the luff, above the head
  // in luff heights (geometry/sail.h).
  const auto chord_y = [&](double w) {
    if (w < 0.0) return sc.tack().y() + w * luff_height;
    return w <= 1.0 ? sc.luff_point(w).y() : sc.head().y() + (w - 1.0) * luff_height;
  };

  // Where Sailcut's chord and twist bend (the clew's height: the leech starts there, the
  // twist is constant below it), its profile factors do (the middle profile's height), and
  // the chord's forward end leaves the luff for the gaff (the head).
  std::vector<double> knots, chord_knots;  // of the profile and twist; of the chord
  if (sc.clew().y() > sc.luff_point(0.0).y() && sc.clew().y() < sc.head().y())
    knots.push_back(luff_fraction_at_height(sc, sc.clew().y()));
  chord_knots = knots;
  // The foot round's lowest point: below the tack, Sailcut's profile goes on (its depth
  // extrapolated), so the stations start there.
  double y_low = sc.tack().y();
  {
    const Vec3 ft = sc.clew() - sc.tack();
    const Vec3 down = Vec3(ft.y(), -ft.x(), 0.0).normalized();
    for (int k = 0; k <= 200; ++k) {
      const double t = k / 200.0;
      y_low = std::min(
          y_low, (sc.tack() + t * ft + d.foot_r * geometry::edge_round(t, d.foot_rp / 100.0) * down).y());
    }
  }
  const double bottom = std::min(0.0, (y_low - sc.tack().y()) / luff_height);
  if (bottom < 0.0) knots.push_back(0.0);
  const double y_mid = sc.tack().y() + d.vertpos / 100.0 * (sc.peak().y() - sc.tack().y());
  if (y_mid < sc.head().y()) knots.push_back(luff_fraction_at_height(sc, y_mid));
  if (has_gaff) chord_knots.push_back(1.0);

  // The leech by points: Sailcut's chord at each height, from its forward end (luff or gaff)
  // to the leech (the clew's x below the clew), as the straight foot-to-head chord plus
  // offsets at kMaxLeechOffsets heights up to the peak; above the head the chord is the head
  // chord plus the offset, tapered to nothing at the peak (geometry/sail.h). A pointed head
  // keeps a 10 mm chord (the mould needs more than 1 mm at every height).
  constexpr double kMinChord_m = 0.01;
  const auto sailcut_chord_m = [&](double w) {
    const double y = chord_y(w);
    const double c = (sc.leech_x(y) - sc.luff_x(y)) / 1000.0;
    return w <= 1.0 && !has_gaff ? std::max(c, kMinChord_m) : c;
  };
  plan.foot_chord_m = sailcut_chord_m(0.0);
  plan.head_chord_m = sailcut_chord_m(1.0);
  plan.roach_m = 0.0;
  plan.roach_shape = geometry::RoachShape::kParabolic;
  plan.leech_offsets.clear();
  const int n_leech = geometry::kMaxLeechOffsets;
  for (double w : luff_fractions(n_leech, chord_knots, 0.0, top)) {
    double offset = 0.0;
    if (w <= 1.0) {
      offset = sailcut_chord_m(w) - (plan.foot_chord_m + (plan.head_chord_m - plan.foot_chord_m) * w);
    } else {  // undo the taper; at the peak itself, its limit (just below it)
      const double wt = std::min(w, top - 1e-6 * (top - 1.0));
      offset = sailcut_chord_m(wt) * (top - 1.0) / (top - wt) - plan.head_chord_m;
    }
    plan.leech_offsets.push_back({w, offset});
  }

  // Stations up to the peak: Sailcut's profile (depth, kleech, kluff) and twist at each
  // chord's height, in the sailcut camber family (Sailcut's own profile).
  const int n = geometry::kMaxMouldStations;
  const std::vector<double> station_v = luff_fractions(n, knots, bottom, top);
  std::vector<SailcutProfile> prof(n);
  std::vector<double> twist(n);
  const double h_span = sc.peak().y() - sc.tack().y();
  for (int k = 0; k < n; ++k) {
    const double y = chord_y(station_v[k]);
    prof[k] = sc.profile_at((y - sc.tack().y()) / h_span);
    twist[k] = sc.twist_deg_at(y);
  }
  plan.sheeting_angle_deg = twist[0];
  plan.camber_family = geometry::CamberFamily::kSailcut;
  plan.stations.clear();
  for (int k = 0; k < n; ++k) {
    geometry::MouldStation st;
    st.height_fraction = station_v[k];
    st.camber_ratio = prof[k].depth;
    st.leech_factor = prof[k].kleech;
    st.luff_factor = prof[k].kluff;
    // Not used by the sailcut family; kept as the profile's draft for a change of family.
    st.draft_fraction = std::clamp(SailcutSurface::profile_draft(prof[k]), geometry::kMinDraftFraction,
                                   geometry::kMaxDraftFraction);
    st.twist_deg = twist[k] - twist[0];
    plan.stations.push_back(st);
  }
  {  // What the monotone cubics between the points and stations leave: chord and depth,
     // against Sailcut's at 1001 heights.
    const geometry::MouldSurface m(plan);
    double chord2 = 0.0, depth2 = 0.0;
    constexpr int kCheck = 1001;
    for (int k = 0; k < kCheck; ++k) {
      const double v = top * k / double(kCheck - 1);
      const double y = chord_y(v);
      const double e_chord = m.chord_m(v) - sailcut_chord_m(v);
      const SailcutProfile p = sc.profile_at((y - sc.tack().y()) / h_span);
      const double e_depth = (m.camber_ratio(v) - p.depth) * sailcut_chord_m(v);
      chord2 += e_chord * e_chord;
      depth2 += e_depth * e_depth;
    }
    out.notes.push_back("leech by " + std::to_string(n_leech) + " points, camber family sailcut (Sailcut's " +
                        "profile) at " + std::to_string(n) + " stations: chord RMS " +
                        fmt(std::sqrt(chord2 / kCheck) * 1000.0) + " mm, maximum depth RMS " +
                        fmt(std::sqrt(depth2 / kCheck) * 1000.0) + " mm from Sailcut's up the luff");
  }
  // Sailcut has no structure: the membrane of the default sloop's sails (resources/examples/
  // default-sloop.json), the main's for a mainsail (luff, foot and head on spars), the
  // genoa's for a jib (luff and head on the stay, the clew held by the sheet).
  structure::MembraneSpec& m = out.sail.membrane;
  m.poisson_ratio = 0.35;
  coupling::FibreLayout fibres;
  if (d.sail_type == "MAINSAIL") {
    m.material = {200000.0, 100000.0, 60000.0};
    m.constraints.fixed_edges = {structure::SailEdge::kLuff, structure::SailEdge::kFoot,
                                 structure::SailEdge::kHead};
    m.edge_reinforcements = {{structure::SailEdge::kLeech, 500000.0}};
    fibres.kind = coupling::FibreLayoutKind::kTriRadial;
    fibres.count = 10;
    fibres.strength_N_each = 100000.0;
  } else {
    m.material = {150000.0, 150000.0, 50000.0};
    m.constraints.fixed_edges = {structure::SailEdge::kLuff, structure::SailEdge::kHead};
    m.constraints.fixed_nodes = {{out.sail.structure_grid.intervals_u, 0}};  // the clew
    m.edge_reinforcements = {{structure::SailEdge::kLeech, 300000.0}, {structure::SailEdge::kFoot, 150000.0}};
    fibres.kind = coupling::FibreLayoutKind::kString;
    fibres.corner = structure::SailCorner::kClew;
    fibres.count = 12;
    fibres.strength_N_each = 100000.0;
  }
  out.sail.fibre_layouts = {fibres};
  out.notes.push_back("structure: the default sloop's " +
                      std::string(d.sail_type == "MAINSAIL" ? "main" : "genoa") +
                      " membrane (a .saildef has none)");
  Validator v = plan.validate("sailcut import: " + plan.name + ".");
  v.throw_if_any();
  return out;
}

Project project_with_sail(const SailcutImport& imported) {
  Project p;
  p.analysis.name = imported.sail.plan.name;
  p.analysis.sails = {imported.sail};
  p.notes = "Imported from Sailcut";
  for (const auto& n : imported.notes) p.notes += "; " + n;
  return p;
}

}  // namespace telltale::io
