// SPDX-License-Identifier: GPL-3.0-or-later
// The output folder of one run: locked for the run's length, so that two runs never write
// into one folder, and cleared of the previous run's files (exactly those its manifest lists,
// never anything else) and of any temporary a killed run left.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace telltale::io {

inline constexpr const char* kManifestFile = "manifest.json";
inline constexpr const char* kLockFile = ".telltale.lock";

/// The run lock of a folder (flock on DIR/.telltale.lock, released when the object goes or the
/// process ends in any way), without touching anything else in the folder: what a writer
/// other than a run (the GUI's exports) holds for as long as it writes there.
class FolderLock {
 public:
  /// Takes the lock of the existing folder `dir`. Throws IoError "<what> 'DIR' is in use by
  /// another run (its lock is held)<advice>" when another holder has it, or naming the cause.
  FolderLock(const std::filesystem::path& dir, const std::string& what, const std::string& advice);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

/// Empty when nobody holds the lock of `dir` now (no lock file, or a free one); else the
/// refusal for a writer that is not a run (the GUI's exports): "the folder 'DIR' is in use by
/// another run (its lock is held: a run is writing there); choose another folder". Creates
/// nothing.
std::string folder_in_use(const std::filesystem::path& dir);

class OutputFolder {
 public:
  /// Creates `dir` if needed and takes its lock (flock on DIR/.telltale.lock, released when
  /// the process ends in any way); then removes the files the last manifest lists and the
  /// temporaries (".<name>.tmp.*") in DIR and DIR/vtp. Throws IoError when another run holds
  /// the lock or the folder cannot be used.
  explicit OutputFolder(std::filesystem::path dir);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// Writes DIR/manifest.json: the files this run wrote (paths relative to DIR).
  void write_manifest(const std::vector<std::string>& files) const;
  /// What opening removed (relative paths), for the log.
  const std::vector<std::string>& removed() const { return removed_; }

 private:
  std::filesystem::path dir_;
  std::optional<FolderLock> lock_;
  std::vector<std::string> removed_;
};

}  // namespace telltale::io
