// SPDX-License-Identifier: GPL-3.0-or-later
// The output folder of one run: locked for the run's length, so that two runs never write
// into one folder, and cleared of the previous run's files (exactly those its manifest lists,
// never anything else) and of any temporary a killed run left.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace telltale::io {

inline constexpr const char* kManifestFile = "manifest.json";
inline constexpr const char* kLockFile = ".telltale.lock";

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
  int lock_fd_ = -1;
  std::vector<std::string> removed_;
};

}  // namespace telltale::io
