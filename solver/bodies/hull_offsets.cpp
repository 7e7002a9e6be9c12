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

double number(const std::string& cell, const std::string& where, Validator& v) {
  try {
    size_t used = 0;
    const double x = std::stod(cell, &used);
    if (used == cell.size() && std::isfinite(x)) return x;
  } catch (const std::exception&) {
  }
  v.require(false, where + " = '" + cell + "', violated constraint: a finite number");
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

}  // namespace

BodyMesh hull_from_offsets_csv_text(const std::string& csv, int n_side, int n_deck) {
  Validator v;
  v.in_range("offsets.n_side", double(n_side), 1.0, 2000.0);
  std::stringstream in(csv);
  std::string line;
  std::getline(in, line);
  const auto head = split(line);
  v.require(head == std::vector<std::string>{"x_m", "z_m", "y_m"},
            "offsets line 1: header '" + trim(line) + "', violated constraint: 'x_m,z_m,y_m'");
  v.throw_if_any();
  std::vector<Station> st;
  for (int no = 2; std::getline(in, line); ++no) {
    if (trim(line).empty()) continue;
    const auto c = split(line);
    const std::string at = "offsets line " + std::to_string(no);
    if (c.size() != 3) {
      v.require(false, at + ": " + std::to_string(c.size()) + " cells, violated constraint: 3 (x_m,z_m,y_m)");
      continue;
    }
    const Vec3 p(number(c[0], at + " x_m", v), number(c[2], at + " y_m", v), number(c[1], at + " z_m", v));
    v.require(p.y() >= 0.0, at + " y_m = " + c[2] + ", violated constraint: y_m >= 0 (a half-breadth)");
    if (st.empty() || st.back().back().x() != p.x()) {
      v.require(st.empty() || p.x() > st.back().back().x(),
                at + " x_m = " + c[0] + ", violated constraint: stations in increasing x_m, bow first");
      v.require(p.z() == 0.0, at + " z_m = " + c[1] + ", violated constraint: a station starts at z_m = 0");
      st.emplace_back();
    } else {
      v.require(p.z() > st.back().back().z(),
                at + " z_m = " + c[1] + ", violated constraint: z_m increasing");
    }
    st.back().push_back(p);
  }
  v.require(st.size() >= 2, "offsets: " + std::to_string(st.size()) + " stations, violated constraint: >= 2");
  for (size_t j = 0; j < st.size(); ++j)
    v.require(st[j].size() >= 2, "offsets station " + std::to_string(j) +
                                     " (x_m = " + std::to_string(st[j].front().x()) +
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
  return hull_from_offsets_csv_text(ss.str(), n_side, n_deck);
}

}  // namespace telltale::bodies
