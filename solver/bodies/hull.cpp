// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodies/hull.h"

#include "bodies/options_table.h"

#include <cmath>

#include "core/constants.h"

namespace telltale::bodies {
namespace {

using constants::kPi;

// One loop: starboard topside up, deck from starboard to port, port topside down; with
// the stations along +X this order makes (loop) x (along) point out of the hull.
std::vector<Vec3> station_loop(const Station& s, int n_deck) {
  std::vector<Vec3> loop(s.begin(), s.end());
  const Vec3 stbd = s.back(), port(s.back().x(), -s.back().y(), s.back().z());
  for (int m = 1; m < n_deck; ++m) loop.push_back(stbd + (port - stbd) * (double(m) / n_deck));
  for (auto it = s.rbegin(); it != s.rend(); ++it) loop.emplace_back(it->x(), -it->y(), it->z());
  return loop;
}

// The flat face closing an end station: rows up the topside, each row straight across
// from starboard to port (its top row is the deck line).
StructuredGrid end_face(const Station& s, int n_deck) {
  StructuredGrid g(n_deck + 1, int(s.size()));
  for (int k = 0; k < g.nj; ++k) {
    const Vec3& a = s[size_t(k)];
    const Vec3 b(a.x(), -a.y(), a.z());
    for (int m = 0; m <= n_deck; ++m) g.at(m, k) = a + (b - a) * (double(m) / n_deck);
  }
  return g;
}

double size_of(const std::vector<Station>& st) {
  double s = 0.0;
  for (const auto& station : st)
    for (const auto& p : station) s = std::max(s, p.norm());
  return s;
}

}  // namespace

BodyMesh hull_from_stations(const std::vector<Station>& st, int n_deck) {
  Validator v;
  v.in_range("hull.stations", double(st.size()), 2.0, 5000.0);
  v.in_range("hull.n_deck", double(n_deck), 1.0, 2000.0);
  v.throw_if_any();
  for (size_t j = 0; j < st.size(); ++j) {
    v.require(st[j].size() == st[0].size() && st[j].size() >= 2,
              "hull station " + std::to_string(j) + ": " + std::to_string(st[j].size()) +
                  " points, violated constraint: the same count (>= 2) at every station");
    if (!st[j].empty())
      v.require(st[j].front().z() == 0.0, "hull station " + std::to_string(j) +
                                              ": first z = " + std::to_string(st[j].front().z()) +
                                              " m, violated constraint: z = 0 (the waterline)");
  }
  v.throw_if_any();
  const auto loop0 = station_loop(st[0], n_deck);
  StructuredGrid side(int(loop0.size()), int(st.size()));
  for (size_t j = 0; j < st.size(); ++j) {
    const auto loop = station_loop(st[j], n_deck);
    for (size_t i = 0; i < loop.size(); ++i) side.at(int(i), int(j)) = loop[i];
  }
  BodyMesh m;
  m.name = "hull";
  m.mirror_z0 = true;
  const double tol = 1e-9 * std::max(size_of(st), 1e-3);
  append_grid(m, side, tol);
  append_grid(m, end_face(st.front(), n_deck), tol);       // normal -X: the bow
  append_grid(m, end_face(st.back(), n_deck), tol, true);  // normal +X: the transom
  return m;
}

void HullSpec::validate(Validator& v) const {
  opt::check_fields(hull_table(), *this, "hull.", v);  // each field's range (bodies/options_table.h)
  if (!v.ok()) return;
  // Against the length: a stem raked beyond 30 % or a transom beyond 10 % folds the mesh.
  v.in_range("hull.stem_rake_m", stem_rake_m, 0.0, 0.3 * length_m, " m");
  v.in_range("hull.transom_rake_m", transom_rake_m, -0.1 * length_m, 0.1 * length_m, " m");
  if (offsets_csv.empty()) return;
  // The table itself (its line and field named), as the mesh would read it.
  // The mesh is checked too (closed, no degenerate panel, positive volume): a station of
  // zero half-breadth between two others, say, folds it.
  Validator table;
  try {
    hull_from_offsets_csv_text(offsets_csv_text, n_side, n_deck).validate(table);
  } catch (const ValidationError& e) {
    for (const std::string& p : e.problems()) table.require(false, p);
  }
  for (const std::string& p : table.problems())
    v.require(false, "hull.offsets_csv ('" + offsets_csv + "'): " + p);
}

BodyMesh hull_mesh(const HullSpec& h) {
  if (h.offsets_csv.empty()) return parametric_hull_mesh(h);
  BodyMesh m;
  try {
    m = hull_from_offsets_csv_text(h.offsets_csv_text, h.n_side, h.n_deck);
  } catch (const ValidationError& e) {
    std::vector<std::string> named;
    for (const std::string& p : e.problems())
      named.push_back("hull.offsets_csv ('" + h.offsets_csv + "'): " + p);
    throw ValidationError(named);
  }
  for (Vec3& x : m.vertices_gff_m) x += Vec3(h.stem_head_gff_m.x(), h.stem_head_gff_m.y(), 0.0);
  return m;
}

std::vector<Station> parametric_hull_stations(const HullSpec& h) {
  Validator v;
  h.validate(v);
  v.throw_if_any();
  auto half_beam = [&](double xi) {  // at the sheer
    const double xm = h.max_beam_fraction;
    if (xi <= xm) return 0.5 * h.beam_m * (1.0 - std::pow(1.0 - xi / xm, h.entry_exponent));
    const double t = (xi - xm) / (1.0 - xm);
    return 0.5 * h.beam_m * (1.0 - (1.0 - h.transom_beam_fraction) * t * t);
  };
  auto sheer = [&](double xi) {
    const double xs = h.lowest_sheer_fraction;
    const double t = xi <= xs ? 1.0 - xi / xs : (xi - xs) / (1.0 - xs);
    return h.freeboard_m + (xi <= xs ? h.sheer_bow_m : h.sheer_stern_m) * t * t;
  };
  std::vector<Station> st;
  for (int j = 0; j <= h.n_length; ++j) {
    const double xi = 0.5 * (1.0 - std::cos(kPi * j / h.n_length));
    const double f = sheer(xi), b = half_beam(xi);
    Station s;
    for (int k = 0; k <= h.n_side; ++k) {
      const double zeta = double(k) / h.n_side;  // z / sheer height
      const double x = h.stem_head_gff_m.x() + xi * h.length_m +
                       h.stem_rake_m * (1.0 - zeta) * (1.0 - xi) * (1.0 - xi) +
                       h.transom_rake_m * zeta * xi * xi;
      s.emplace_back(x, b * (1.0 - h.flare * (1.0 - zeta)), zeta * f);
    }
    st.push_back(std::move(s));
  }
  return st;
}

BodyMesh parametric_hull_mesh(const HullSpec& h) {
  BodyMesh m = hull_from_stations(parametric_hull_stations(h), h.n_deck);
  for (auto& p : m.vertices_gff_m) p.y() += h.stem_head_gff_m.y();
  return m;
}

}  // namespace telltale::bodies
