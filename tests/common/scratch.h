// SPDX-License-Identifier: GPL-3.0-or-later
// The tests' one scratch folder: unique to the test and to the process, under the build
// tree. ctest runs every TEST as its own process and several at once (-j), each running
// its fixture's SetUpTestSuite; a test executable run by hand runs every TEST in one
// process. A folder shared by name (or by a fixed file in it) is emptied by one process
// while another reads it, so every folder is named after the test and the pid.
//
//   const std::filesystem::path dir = telltale::tests::scratch_dir("run");
//   // <build>/test-scratch/<Suite>.<Test>.<pid>/run, empty
//
// The folders are kept after a failure (for a person to look in) and removed when the
// process ends with every test passed.
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

namespace telltale::tests {

namespace detail {

/// The test folders this process made; removed at exit if every test passed.
struct ScratchRegistry {
  std::mutex mutex;
  std::vector<std::filesystem::path> folders;
  ~ScratchRegistry() {
    // gtest's UnitTest is never destroyed, so it can still be asked here.
    if (!::testing::UnitTest::GetInstance()->Passed()) return;
    std::error_code ignored;  // a folder already gone is no failure at exit
    for (const auto& f : folders) std::filesystem::remove_all(f, ignored);
  }
};

inline ScratchRegistry& scratch_registry() {
  static ScratchRegistry registry;
  return registry;
}

/// "<Suite>.<Test>" of the running test; "<Suite>" inside SetUpTestSuite; "process"
/// outside any test. '/' of parameterised names becomes '_'.
inline std::string current_test_name() {
  const ::testing::UnitTest* unit = ::testing::UnitTest::GetInstance();
  std::string name = "process";
  if (const auto* info = unit->current_test_info())
    name = std::string(info->test_suite_name()) + "." + info->name();
  else if (const auto* suite = unit->current_test_suite())
    name = suite->name();
  std::replace(name.begin(), name.end(), '/', '_');
  return name;
}

}  // namespace detail

/// This test's and this process's folder `name`, emptied and created:
/// <build>/test-scratch/<Suite>.<Test>.<pid>/<name>.
inline std::filesystem::path scratch_dir(const std::string& name) {
  const std::filesystem::path test_folder = std::filesystem::path(TELLTALE_BINARY_DIR) / "test-scratch" /
                                            (detail::current_test_name() + "." + std::to_string(::getpid()));
  {
    detail::ScratchRegistry& r = detail::scratch_registry();
    const std::lock_guard<std::mutex> lock(r.mutex);
    if (std::find(r.folders.begin(), r.folders.end(), test_folder) == r.folders.end())
      r.folders.push_back(test_folder);
  }
  const std::filesystem::path dir = test_folder / name;
  std::filesystem::remove_all(dir);  // a recycled pid's leftover from an earlier failed run
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace telltale::tests
