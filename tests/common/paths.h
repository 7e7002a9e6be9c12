// SPDX-License-Identifier: GPL-3.0-or-later
// The checkout's and the build's folders for the tests, as values from one generated unit
// (tests/CMakeLists.txt writes it into the build tree) rather than as compile definitions.
// A -D holding an absolute path is part of every unit's compile command, and so of its
// ccache key: a clone in another folder (as CI and scripts/test.sh's fresh clones make)
// would recompile every test unit. With the values here, only the one generated unit does.
// Every test unit gets this header (telltale_add_gtest force-includes it).
//
//   std::filesystem::path(TELLTALE_SOURCE_DIR) / "resources" / "examples"
//   std::string(TELLTALE_BINARY_DIR) + "/tests/viz/renders"
#pragma once

namespace telltale::tests {

/// PROJECT_SOURCE_DIR of the build: the checkout.
const char* source_dir();
/// PROJECT_BINARY_DIR of the build.
const char* binary_dir();

}  // namespace telltale::tests

#define TELLTALE_SOURCE_DIR (::telltale::tests::source_dir())
#define TELLTALE_BINARY_DIR (::telltale::tests::binary_dir())
