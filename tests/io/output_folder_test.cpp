// SPDX-License-Identifier: GPL-3.0-or-later
// The run lock of a folder (io/output_folder.h) between a run (OutputFolder, as
// `telltale-cli run --out` takes it) and a writer that is not a run (FolderLock, the GUI's
// exports): each refuses the folder while the other holds it, naming the folder, and only a
// run clears what the last manifest lists; the probe (folder_in_use) creates nothing.
#include "io/output_folder.h"

#include <gtest/gtest.h>

#include <fstream>

#include "io/atomic_file.h"
#include "tests/common/scratch.h"

namespace telltale::io {
namespace {

namespace fs = std::filesystem;

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST(OutputFolderLock, ARunAndAnExportRefuseEachOthersFolder) {
  const fs::path dir = tests::scratch_dir("locked");
  EXPECT_EQ(folder_in_use(dir), "");
  EXPECT_EQ(entries(dir), 0);  // the probe made no lock file
  {
    const FolderLock gui(dir, "the folder", "; choose another folder");
    EXPECT_NE(folder_in_use(dir).find("the folder '" + dir.string() + "' is in use by another run"),
              std::string::npos);
    try {
      const OutputFolder run(dir);
      ADD_FAILURE() << "a run took a folder an export holds";
    } catch (const IoError& e) {
      EXPECT_EQ(std::string(e.what()),
                "output folder '" + dir.string() +
                    "' is in use by another run (its lock is held); use another --out folder");
    }
  }
  EXPECT_EQ(folder_in_use(dir), "");  // released with the object
  {
    const OutputFolder run(dir);
    EXPECT_FALSE(folder_in_use(dir).empty());
    try {
      const FolderLock gui(dir, "the folder", "; choose another folder");
      ADD_FAILURE() << "an export took a folder a run holds";
    } catch (const IoError& e) {
      EXPECT_EQ(std::string(e.what()),
                "the folder '" + dir.string() +
                    "' is in use by another run (its lock is held); choose another folder");
    }
  }
}

// An export's lock leaves the last run's files alone (a run removes what its manifest lists).
TEST(OutputFolderLock, AnExportsLockRemovesNothing) {
  const fs::path dir = tests::scratch_dir("kept");
  write_file_atomic(dir / "history.csv", "step\n1\n");
  write_file_atomic(dir / kManifestFile,
                    R"({"format": "telltale-manifest", "version": 1, "files": ["history.csv"]})");
  { const FolderLock gui(dir, "the folder", "; choose another folder"); }
  EXPECT_TRUE(fs::exists(dir / "history.csv"));
  EXPECT_TRUE(fs::exists(dir / kManifestFile));
  { const OutputFolder run(dir); }
  EXPECT_FALSE(fs::exists(dir / "history.csv"));  // the run's own clearing, as before
}

}  // namespace
}  // namespace telltale::io
