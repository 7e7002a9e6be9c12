// SPDX-License-Identifier: GPL-3.0-or-later
// STEP / IGES export of each sail as one B-spline surface (OpenCASCADE, linked
// PRIVATE: no OCCT type appears here), so a sailmaker's CAD can open the flying shape.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "io/mesh_export.h"

namespace telltale::io {

enum class CadFormat { kStep, kIges };

/// One face per grid: a B-spline surface interpolating every grid point
/// (GeomAPI_PointsToBSplineSurface::Interpolate), U along the grid's i (luff -> leech),
/// V along j (foot -> head). Units: millimetres in the file, as CAD expects; the
/// coordinates are the GFF. Throws IoError.
void export_cad(const std::filesystem::path& path, const std::vector<NamedGrid>& sails, CadFormat format);

/// JSON side file naming each face's edges and corners: luff (u = 0), leech (u = 1),
/// foot (v = 0), head (v = 1); tack, clew, head and peak corners with GFF coordinates [m].
void write_cad_names(const std::filesystem::path& path, const std::vector<NamedGrid>& sails,
                     const std::string& cad_file_name);

/// Reads a STEP or IGES file back with OpenCASCADE and returns, for face `face_index`,
/// the largest distance [m] from any of `points_gff_m` to that face's surface.
/// Used by the round-trip test (issue 5: "the same surface to 1 mm").
double max_deviation_from_cad_m(const std::filesystem::path& path, int face_index,
                                const std::vector<Vec3>& points_gff_m);

/// Number of faces in a STEP or IGES file.
int cad_face_count(const std::filesystem::path& path);

}  // namespace telltale::io
