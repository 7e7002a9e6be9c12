// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/output_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/json_reader.h"

namespace telltale::io {
namespace {

namespace fs = std::filesystem;

// A manifest entry is removed only if it is a plain relative path inside the folder
// ("vtp/step_00001_sails.vtp"): no "..", no absolute path, no lock or manifest itself.
bool removable_entry(const std::string& s) {
  if (s.empty() || s.size() > 4096) return false;
  const fs::path p(s);
  if (p.is_absolute() || p.has_root_name()) return false;
  for (const auto& part : p)
    if (part == ".." || part == ".") return false;
  return s != kLockFile && s != kManifestFile;
}

bool is_temporary(const std::string& name) {
  return name.size() > 1 && name[0] == '.' && name.find(".tmp.") != std::string::npos;
}

}  // namespace

FolderLock::FolderLock(const fs::path& dir, const std::string& what, const std::string& advice) {
  const fs::path lock = dir / kLockFile;
  fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw IoError("cannot create the lock file '" + lock.string() + "': " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int e = errno;
    ::close(fd_);
    fd_ = -1;
    throw IoError(what + " '" + dir.string() + "' is in use by another run" +
                  (e == EWOULDBLOCK ? " (its lock is held)" + advice : std::string(": ") + std::strerror(e)));
  }
}

FolderLock::~FolderLock() {
  if (fd_ >= 0) ::close(fd_);  // releases the flock
}

std::string folder_in_use(const fs::path& dir) {
  const fs::path lock = dir / kLockFile;
  const int fd = ::open(lock.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return {};  // no lock file: no run has written there
  const bool held = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // (releases the lock if this probe took it)
  if (!held) return {};
  return "the folder '" + dir.string() +
         "' is in use by another run (its lock is held: a run is writing there); choose another folder";
}

OutputFolder::OutputFolder(fs::path dir) : dir_(std::move(dir)) {
  ensure_writable_directory(dir_);
  lock_.emplace(dir_, "output folder", "; use another --out folder");
  // The last run's files, exactly as its manifest lists them.
  std::error_code ec;
  const fs::path manifest = dir_ / kManifestFile;
  if (fs::is_regular_file(manifest, ec)) {
    try {
      const nlohmann::json doc = parse_json_text(read_input_file(manifest, 64u << 20), manifest.string());
      if (doc.is_object() && doc.contains("files") && doc["files"].is_array())
        for (const auto& f : doc["files"]) {
          if (!f.is_string() || !removable_entry(f.get<std::string>())) continue;
          const fs::path p = dir_ / f.get<std::string>();
          if (fs::is_regular_file(fs::symlink_status(p, ec)) && fs::remove(p, ec)) removed_.push_back(f);
        }
    } catch (const IoError&) {
      // A damaged manifest removes nothing (never guess which files were the run's).
    }
    fs::remove(manifest, ec);
  }
  // Temporaries a killed run left (written as ".<name>.tmp.<suffix>" by io/atomic_file.h).
  for (const fs::path& d : {dir_, dir_ / "vtp"}) {
    if (!fs::is_directory(d, ec)) continue;
    for (const auto& e : fs::directory_iterator(d, ec)) {
      const std::string name = e.path().filename().string();
      if (is_temporary(name) && e.is_regular_file(ec) && fs::remove(e.path(), ec))
        removed_.push_back(fs::relative(e.path(), dir_, ec).string());
    }
  }
}

OutputFolder::~OutputFolder() = default;

void OutputFolder::write_manifest(const std::vector<std::string>& files) const {
  nlohmann::json doc = {{"format", "telltale-manifest"}, {"version", 1}, {"files", files}};
  write_file_atomic(dir_ / kManifestFile, doc.dump(2) + "\n");
}

}  // namespace telltale::io
