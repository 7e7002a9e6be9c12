// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/mesh_export.h"

#include <Eigen/Geometry>
#include <cstdint>
#include <cstring>
#include <iomanip>
#include <sstream>

#include "io/atomic_file.h"

namespace telltale::io {
namespace {

void check_finite(const NamedGrid& g) {
  for (const auto& p : g.grid.points_gff_m)
    if (!p.allFinite()) throw IoError("mesh export: grid '" + g.name + "' holds a non-finite coordinate");
}

void put_float(std::string& out, float f) {
  char b[4];
  std::memcpy(b, &f, 4);  // x86-64 and aarch64 are little-endian, as STL requires
  out.append(b, 4);
}

void put_triangle(std::string& out, const Vec3& a, const Vec3& b, const Vec3& c) {
  Vec3 n = (b - a).cross(c - a);
  const double len = n.norm();
  n = len > 0 ? Vec3(n / len) : Vec3::Zero();
  for (const Vec3* v : std::initializer_list<const Vec3*>{&n, &a, &b, &c})
    for (int k = 0; k < 3; ++k) put_float(out, static_cast<float>((*v)[k]));
  out.append(2, '\0');  // attribute byte count
}

}  // namespace

std::string to_obj(const std::vector<NamedGrid>& grids) {
  std::ostringstream os;
  os << "# Telltale flying shape, GFF coordinates in metres\n" << std::setprecision(10);
  int base = 1;  // OBJ indices are 1-based and global
  for (const auto& ng : grids) {
    check_finite(ng);
    const auto& g = ng.grid;
    os << "o " << ng.name << "\ng " << ng.name << "\n";
    for (const auto& p : g.points_gff_m) os << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    for (int j = 0; j + 1 < g.nj; ++j)
      for (int i = 0; i + 1 < g.ni; ++i) {
        const int a = base + j * g.ni + i;
        os << "f " << a << " " << a + 1 << " " << a + 1 + g.ni << " " << a + g.ni << "\n";
      }
    base += static_cast<int>(g.points_gff_m.size());
  }
  return os.str();
}

void write_obj(const std::filesystem::path& path, const std::vector<NamedGrid>& grids) {
  write_file_atomic(path, to_obj(grids));
}

std::string to_binary_stl(const std::vector<NamedGrid>& grids) {
  uint32_t ntri = 0;
  for (const auto& ng : grids) {
    check_finite(ng);
    ntri += 2u * static_cast<uint32_t>(std::max(0, ng.grid.panel_count()));
  }
  std::string out(80, ' ');
  const char head[] = "Telltale flying shape (GFF, metres)";
  std::memcpy(out.data(), head, sizeof(head) - 1);
  char nb[4];
  std::memcpy(nb, &ntri, 4);
  out.append(nb, 4);
  for (const auto& ng : grids) {
    const auto& g = ng.grid;
    for (int j = 0; j + 1 < g.nj; ++j)
      for (int i = 0; i + 1 < g.ni; ++i) {
        put_triangle(out, g.at(i, j), g.at(i + 1, j), g.at(i + 1, j + 1));
        put_triangle(out, g.at(i, j), g.at(i + 1, j + 1), g.at(i, j + 1));
      }
  }
  return out;
}

void write_binary_stl(const std::filesystem::path& path, const std::vector<NamedGrid>& grids) {
  write_file_atomic(path, to_binary_stl(grids));
}

}  // namespace telltale::io
