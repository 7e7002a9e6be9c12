// SPDX-License-Identifier: GPL-3.0-or-later
// The example boat for the VPP tests: resources/examples/yd40-boat.json.
#pragma once
#include <filesystem>

#include "vpp/boat_reader.h"

namespace telltale::vpp::test {

inline Boat yd40() {
  return read_boat(std::filesystem::path(TELLTALE_SOURCE_DIR) / "resources/examples/yd40-boat.json").boat;
}

}  // namespace telltale::vpp::test
