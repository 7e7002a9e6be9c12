// SPDX-License-Identifier: GPL-3.0-or-later
// STEP / IGES export of each sail as one B-spline surface (OpenCASCADE, linked
// PRIVATE: no OCCT type appears here), so a sailmaker's CAD can open the flying shape.
#pragma once
#include <cmath>
#include <filesystem>
#include <map>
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

/// STEP: the names below are also written into the file (read_step_names). IGES: no names.
/// JSON side file naming each face's edges and corners: luff (u = 0), leech (u = 1),
/// foot (v = 0), head (v = 1); tack, clew, head and peak corners with GFF coordinates [m].
/// For a STEP file (.step / .stp) each face also lists "step_names": the entity names below.
void write_cad_names(const std::filesystem::path& path, const std::vector<NamedGrid>& sails,
                     const std::string& cad_file_name);

/// Names written into the STEP file itself (export_cad with kStep; the side file above says
/// the same): each sail is a shape named after the sail (its STEP PRODUCT), its edges are
/// "<sail>.edge.luff|leech|foot|head" and its corners "<sail>.corner.tack|clew|head|peak"
/// (names of the EDGE_CURVE / VERTEX_POINT entities).
enum class CadShapeKind { kFace, kEdge, kVertex, kOther };
struct CadNamedShape {
  std::string part;  ///< name of the top-level shape (the sail)
  std::string name;  ///< the entity's own name (= part for the sail's face)
  CadShapeKind kind = CadShapeKind::kOther;
  Vec3 point_gff_m = Vec3::Zero();        ///< vertex: its point; edge: its mid point; face: S(u_mid, v_mid)
  double max_deviation_m = std::nan("");  ///< face: largest distance [m] of the check points, NaN if none
};

/// Reads a STEP file with OpenCASCADE's XDE reader (STEPCAFControl_Reader): every top-level
/// shape and its named sub-shapes, in file order. `check_points` maps a face name to points
/// whose largest distance to that face is returned in max_deviation_m. Throws IoError.
std::vector<CadNamedShape> read_step_names(const std::filesystem::path& path,
                                           const std::map<std::string, std::vector<Vec3>>& check_points = {});

/// Reads a STEP or IGES file back with OpenCASCADE and returns, for face `face_index`,
/// the largest distance [m] from any of `points_gff_m` to that face's surface.
/// Used by the round-trip test (the same surface to 1 mm, a sailmaker's cutting tolerance).
double max_deviation_from_cad_m(const std::filesystem::path& path, int face_index,
                                const std::vector<Vec3>& points_gff_m);

/// Number of faces in a STEP or IGES file.
int cad_face_count(const std::filesystem::path& path);

}  // namespace telltale::io
