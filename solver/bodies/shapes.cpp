// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodies/shapes.h"

#include "bodies/options_table.h"

#include <cmath>

#include "core/constants.h"

namespace telltale::bodies {
namespace {

using constants::kPi;

void check_counts(Validator& v, const std::string& field, int n, int lo) {
  v.in_range(field, double(n), double(lo), 2000.0);
}

// Merge distance for coincident grid points: far below any panel, far above round-off.
double merge_tol(double size_m) {
  return 1e-9 * std::max(size_m, 1e-3);
}

}  // namespace

BodyMesh revolution_mesh(const std::vector<double>& x_m, const std::vector<double>& r_m, int n_around,
                         const Vec3& centre) {
  StructuredGrid g(n_around + 1, int(x_m.size()));
  double size = 0.0;
  for (int j = 0; j < g.nj; ++j) {
    for (int i = 0; i <= n_around; ++i) {
      const double phi = 2.0 * kPi * (i % n_around) / n_around;  // the seam repeats i = 0 exactly
      g.at(i, j) =
          centre + Vec3(x_m[size_t(j)], r_m[size_t(j)] * std::cos(phi), r_m[size_t(j)] * std::sin(phi));
    }
    size = std::max(size, std::hypot(x_m[size_t(j)], r_m[size_t(j)]));
  }
  BodyMesh m;
  append_grid(m, g, merge_tol(size));  // (around) x (along +X) points outward
  return m;
}

BodyMesh sphere_mesh(double radius_m, int n_lat, int n_lon, const Vec3& centre) {
  return spheroid_mesh(radius_m, radius_m, n_lat, n_lon, centre);
}

BodyMesh spheroid_mesh(double a_m, double b_m, int n_lat, int n_lon, const Vec3& centre) {
  Validator v;
  v.positive("spheroid.a_m", a_m, " m");
  v.positive("spheroid.b_m", b_m, " m");
  check_counts(v, "spheroid.n_lat", n_lat, 2);
  check_counts(v, "spheroid.n_lon", n_lon, 3);
  v.throw_if_any();
  std::vector<double> x(size_t(n_lat + 1)), r(size_t(n_lat + 1));
  for (int j = 0; j <= n_lat; ++j) {
    const double t = kPi * j / n_lat;
    x[size_t(j)] = -a_m * std::cos(t);
    r[size_t(j)] = (j == 0 || j == n_lat) ? 0.0 : b_m * std::sin(t);
  }
  BodyMesh m = revolution_mesh(x, r, n_lon, centre);
  m.name = a_m == b_m ? "sphere" : "spheroid";
  return m;
}

void MastSpec::validate(Validator& v) const {
  opt::check_fields(mast_table(), *this, "mast.", v);  // each field's range (bodies/options_table.h)
  v.in_range("mast.foot_gff_m.z", foot_gff_m.z(), 0.0, 1e3, " m");  // nothing under the water
  if (section == MastSection::kWingMast) {
    v.in_range("mast.thickness_m / mast.chord_m", thickness_m / chord_m, 0.01, 0.6);
    v.require(n_around % 2 == 0, "mast.n_around = " + std::to_string(n_around) +
                                     ", violated constraint: n_around even for a wing mast");
  }
}

std::vector<Eigen::Vector2d> section_outline(const MastSpec& s) {
  std::vector<Eigen::Vector2d> out;
  const double c = std::cos(s.rotation_rad), sn = std::sin(s.rotation_rad);
  for (int k = 0; k < s.n_around; ++k) {
    const double b = 2.0 * kPi * k / s.n_around;
    Eigen::Vector2d p;
    if (s.section == MastSection::kWingMast) {
      // NACA 4-digit thickness (Abbott & von Doenhoff eq. 6.2, closed trailing edge);
      // cosine spacing round the nose; trailing edge at k = 0, nose at k = n/2.
      const double x = 0.5 * (1.0 + std::cos(b));
      const double yt =
          5.0 * (s.thickness_m / s.chord_m) *
          (0.2969 * std::sqrt(x) - 0.1260 * x - 0.3516 * x * x + 0.2843 * x * x * x - 0.1036 * x * x * x * x);
      p = {(x - 0.5) * s.chord_m, (std::sin(b) >= 0.0 ? 1.0 : -1.0) * yt * s.chord_m};
      if (k == 0 || 2 * k == s.n_around) p.y() = 0.0;
    } else {
      const double t = s.section == MastSection::kCircular ? s.chord_m : s.thickness_m;  // diameter = chord
      p = {0.5 * s.chord_m * std::cos(b), 0.5 * t * std::sin(b)};
    }
    out.emplace_back(c * p.x() - sn * p.y(), sn * p.x() + c * p.y());
  }
  return out;
}

BodyMesh mast_mesh(const MastSpec& s) {
  Validator v;
  s.validate(v);
  v.throw_if_any();
  const auto outline = section_outline(s);
  const bool on_water = s.foot_gff_m.z() == 0.0;
  const int n = s.n_around;
  StructuredGrid side(n + 1, s.n_height + 1);
  for (int j = 0; j <= s.n_height; ++j) {
    const double t = double(j) / s.n_height;
    // fine at the masthead (and at a closed base): the caps' corners
    const double f = on_water ? std::sin(0.5 * kPi * t) : 0.5 * (1.0 - std::cos(kPi * t));
    for (int i = 0; i <= n; ++i) {
      const auto& q = outline[size_t(i % n)];
      side.at(i, j) = s.foot_gff_m + Vec3(q.x(), q.y(), s.height_m * f);
    }
  }
  BodyMesh m;
  m.name = "mast";
  m.mirror_z0 = on_water;
  const double tol = merge_tol(s.height_m);
  append_grid(m, side, tol);
  auto cap = [&](double z, bool top) {
    StructuredGrid g(n + 1, s.n_cap + 1);
    for (int j = 0; j <= s.n_cap; ++j) {
      const double scale = std::cos(0.5 * kPi * j / s.n_cap);  // small rings at the rim
      for (int i = 0; i <= n; ++i) {
        const auto& q = outline[size_t(i % n)];
        g.at(i, j) = s.foot_gff_m + Vec3(scale * q.x(), scale * q.y(), z);
      }
    }
    append_grid(m, g, tol, !top);  // (around) x (inward) points up: flip for the base
  };
  cap(s.height_m, true);
  if (!on_water) cap(0.0, false);
  return m;
}

}  // namespace telltale::bodies
