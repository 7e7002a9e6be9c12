// SPDX-License-Identifier: GPL-3.0-or-later
// Shared helpers of the io tests: a fresh scratch directory per test.
#pragma once
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace telltale::io::testing {

inline std::filesystem::path scratch_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir = std::filesystem::path(TELLTALE_BINARY_DIR) / "test-scratch" / "io" /
                                    (std::string(info->test_suite_name()) + "." + info->name() + "." + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace telltale::io::testing
