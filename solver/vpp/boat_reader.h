// SPDX-License-Identifier: GPL-3.0-or-later
// Reads a VPP boat file (JSON, "format": "telltale-vpp-boat", version 1; the example is
// resources/examples/yd40-boat.json). Every field is range-checked as it is read
// (io::JsonReader: the message names the JSON path, the value and the limit), then the
// whole boat goes through validate(). The boat joins the project file later.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "io/json_reader.h"
#include "vpp/boat.h"

namespace telltale::vpp {

struct BoatFile {
  Boat boat;
  std::vector<std::string> warnings;  ///< unknown keys, DSYHS range extrapolations
};

/// The boat's fields (name, hull, keel, rudder, rig, stability, clr_depth_m) from one JSON
/// object: the boat file's root or the project's "vpp.boat" (vpp/project_vpp.h). Each
/// value range-checked into r's diagnostics, with its JSON path.
Boat read_boat_fields(io::JsonReader& r);

/// Throws io::IoError (unreadable file, JSON syntax) or ValidationError (every problem).
BoatFile read_boat(const std::filesystem::path& path);
BoatFile parse_boat(const std::string& json_text, const std::string& source_name);

}  // namespace telltale::vpp
