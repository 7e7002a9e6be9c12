// SPDX-License-Identifier: GPL-3.0-or-later
// Flying-shape / mould export as triangle or quad meshes: Wavefront OBJ and binary STL.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "core/types.h"

namespace telltale::io {

/// One named surface grid (a sail's mould or flying shape) in the GFF [m].
struct NamedGrid {
  std::string name;
  StructuredGrid grid;
};

/// OBJ text: one group `g <name>` of quads per grid, vertices in metres.
std::string to_obj(const std::vector<NamedGrid>& grids);
void write_obj(const std::filesystem::path& path, const std::vector<NamedGrid>& grids);

/// Binary STL (80-byte header, little-endian float32 triangles, two per quad).
std::string to_binary_stl(const std::vector<NamedGrid>& grids);
void write_binary_stl(const std::filesystem::path& path, const std::vector<NamedGrid>& grids);

}  // namespace telltale::io
