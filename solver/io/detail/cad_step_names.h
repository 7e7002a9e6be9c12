// SPDX-License-Identifier: GPL-3.0-or-later
// Internal to io (includes OpenCASCADE headers; not for other libraries): the STEP file
// written through OpenCASCADE's XDE document, so the sail, its edges and its corners carry
// their names in the file itself (cad_export.h describes the names).
#pragma once
#include <TopoDS_Face.hxx>

#include <filesystem>
#include <vector>

#include "io/mesh_export.h"

namespace telltale::io::detail {

/// Writes `faces` (one per sail, in order) as a named STEP file at `path`. Returns false if
/// the translator fails; OCCT exceptions pass through.
bool write_named_step(const std::filesystem::path& path, const std::vector<NamedGrid>& sails,
                      const std::vector<TopoDS_Face>& faces);

}  // namespace telltale::io::detail
