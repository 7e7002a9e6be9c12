// SPDX-License-Identifier: GPL-3.0-or-later
// Hull from an offset table (CSV): stations of (x, z, half-breadth) points.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "bodies/hull.h"

namespace telltale::bodies {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  const auto b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) out.push_back(trim(cell));
  return out;
}

// A coordinate's magnitude limit: 10 km, far beyond any hull's lines, so that the
// resampling's lengths and the mesh's products stay finite.
constexpr double kMaxOffset_m = 1e4;

double number(const std::string& cell, const std::string& where, Validator& v) {
  try {
    size_t used = 0;
    const double x = std::stod(cell, &used);
    if (used == cell.size() && std::isfinite(x) && std::abs(x) <= kMaxOffset_m) return x;
  } catch (const std::exception&) {
  }
  v.require(false, where + " = '" + cell + "', violated constraint: a finite number of at most 1e4 m");
  return 0.0;
}

// The topside polyline resampled to n + 1 points equally spaced along its length.
Station resample(const Station& s, int n) {
  std::vector<double> len(1, 0.0);
  for (size_t k = 1; k < s.size(); ++k) len.push_back(len.back() + (s[k] - s[k - 1]).norm());
  Station out;
  size_t seg = 1;
  for (int i = 0; i <= n; ++i) {
    const double target = len.back() * i / n;
    while (seg + 1 < s.size() && len[seg] < target) ++seg;
    const double span = len[seg] - len[seg - 1];
    const double t = span > 0.0 ? std::clamp((target - len[seg - 1]) / span, 0.0, 1.0) : 0.0;
    out.push_back(s[seg - 1] + t * (s[seg] - s[seg - 1]));
  }
  return out;
}

// A value as a person wrote it: 6 significant digits, no trailing zeros.
std::string fmt(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

}  // namespace

BodyMesh hull_from_offsets_csv_text(const std::string& csv, int n_side, int n_deck) {
  Validator v;
  v.in_range("offsets.n_side", double(n_side), 1.0, 2000.0);
  std::stringstream in(csv);
  std::string line;
  if (!std::getline(in, line) || trim(line).empty())
    v.require(false,
              "offsets line 1: header '" + trim(line) +
                  "' (the file is empty or starts with an empty line), violated constraint: 'x_m,z_m,y_m'");
  v.throw_if_any();
  const auto head = split(line);
  v.require(head == std::vector<std::string>{"x_m", "z_m", "y_m"},
            "offsets line 1: header '" + trim(line) + "', violated constraint: 'x_m,z_m,y_m'");
  v.throw_if_any();
  static const char* const kField[3] = {"x_m", "z_m", "y_m"};
  std::vector<Station> st;
  for (int no = 2; std::getline(in, line); ++no) {
    if (trim(line).empty()) continue;
    const auto c = split(line);
    const std::string at = "offsets line " + std::to_string(no);
    if (c.size() != 3) {
      const std::string got = std::to_string(c.size()) + " cells '" + trim(line) + "'";
      v.require(false, c.size() < 3 ? at + " " + kField[c.size()] + " = (missing: " + got +
                                          "), violated constraint: 3 cells x_m,z_m,y_m"
                                    : at + ": " + got + ", violated constraint: 3 cells x_m,z_m,y_m");
      continue;
    }
    Validator cells;  // a row with a bad number is not checked further (its 0 would mislead)
    const Vec3 p(number(c[0], at + " x_m", cells), number(c[2], at + " y_m", cells),
                 number(c[1], at + " z_m", cells));
    if (!cells.ok()) {
      for (const std::string& m : cells.problems()) v.require(false, m);
      continue;
    }
    v.require(p.y() >= 0.0, at + " y_m = " + c[2] + ", violated constraint: y_m >= 0 (a half-breadth)");
    if (st.empty() || st.back().back().x() != p.x()) {
      if (!st.empty() && !(p.x() > st.back().back().x()))
        v.require(false, at + " x_m = " + c[0] + ", violated constraint: x_m > " + fmt(st.back().back().x()) +
                             " (the previous station's; stations in increasing x_m, bow first)");
      v.require(p.z() == 0.0,
                at + " z_m = " + c[1] + ", violated constraint: z_m = 0 (a station starts at the waterline)");
      st.emplace_back();
    } else if (!(p.z() > st.back().back().z())) {
      v.require(false, at + " z_m = " + c[1] + ", violated constraint: z_m > " + fmt(st.back().back().z()) +
                           " (the previous point's; z_m increasing up a station)");
    }
    st.back().push_back(p);
  }
  v.throw_if_any();  // (the stations' counts below would only repeat a bad row's skip)
  v.require(st.size() >= 2, "offsets: " + std::to_string(st.size()) + " stations, violated constraint: >= 2");
  for (size_t j = 0; j < st.size(); ++j)
    v.require(st[j].size() >= 2, "offsets station " + std::to_string(j) +
                                     " (x_m = " + fmt(st[j].front().x()) +
                                     "): 1 point, violated constraint: >= 2 (waterline and sheer)");
  v.throw_if_any();
  for (auto& s : st) s = resample(s, n_side);
  return hull_from_stations(st, n_deck);
}

BodyMesh hull_from_offsets_csv(const std::filesystem::path& path, int n_side, int n_deck) {
  std::ifstream f(path);
  if (!f) throw ValidationError({"offsets file '" + path.string() + "': cannot be read"});
  std::stringstream ss;
  ss << f.rdbuf();
  try {
    return hull_from_offsets_csv_text(ss.str(), n_side, n_deck);
  } catch (const ValidationError& e) {
    std::vector<std::string> named;
    for (const std::string& p : e.problems()) named.push_back("offsets file '" + path.string() + "': " + p);
    throw ValidationError(named);
  }
}

}  // namespace telltale::bodies
