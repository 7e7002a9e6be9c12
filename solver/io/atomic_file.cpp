// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace telltale::io {
namespace {

std::string errno_text(const std::string& what, const std::filesystem::path& p) {
  return what + " '" + p.string() + "': " + std::strerror(errno);
}

// Writes all bytes, retrying on short writes and EINTR (SIGINT handlers may interrupt).
bool write_all(int fd, std::string_view data) {
  const char* ptr = data.data();
  size_t left = data.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, ptr, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    ptr += n;
    left -= static_cast<size_t>(n);
  }
  return true;
}

void fsync_directory(const std::filesystem::path& dir) {
  const int dfd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (dfd >= 0) {
    ::fsync(dfd);  // best effort: some file systems refuse fsync on directories
    ::close(dfd);
  }
}

// Renames the finished temporary onto `path` (atomic on POSIX) and makes the rename durable;
// on failure the temporary is removed and the target left as it was.
void commit_temporary(const std::filesystem::path& tmp, const std::filesystem::path& path,
                      const std::filesystem::path& dir, bool sync_directory = true) {
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const int e = errno;
    ::unlink(tmp.c_str());
    errno = e;
    throw IoError(errno_text("cannot rename the temporary file onto", path));
  }
  if (sync_directory) fsync_directory(dir);
}

}  // namespace

void write_file_atomic(const std::filesystem::path& path, std::string_view content, Sync sync) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  std::string tmpl = (dir / ("." + path.filename().string() + ".tmp.XXXXXX")).string();
  std::vector<char> buf(tmpl.begin(), tmpl.end());
  buf.push_back('\0');
  const int fd = ::mkstemp(buf.data());
  if (fd < 0) throw IoError(errno_text("cannot create a temporary file in", dir));
  const std::filesystem::path tmp(buf.data());
  const bool ok = write_all(fd, content) && ::fsync(fd) == 0;
  const int saved = errno;
  ::fchmod(fd, 0644);
  ::close(fd);
  if (!ok) {
    ::unlink(tmp.c_str());
    errno = saved;
    throw IoError(errno_text("cannot write", path));
  }
  commit_temporary(tmp, path, dir, sync == Sync::kDurable);
}

void append_file(const std::filesystem::path& path, std::string_view content) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT, 0644);
  if (fd < 0) throw IoError(errno_text("cannot open for appending", path));
  const bool ok = write_all(fd, content) && ::fdatasync(fd) == 0;
  const int saved = errno;
  ::close(fd);
  if (!ok) {
    errno = saved;
    throw IoError(errno_text("cannot append to", path));
  }
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(errno_text("cannot open", path));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw IoError(errno_text("cannot read", path));
  return ss.str();
}

void ensure_writable_directory(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError("cannot create output directory '" + dir.string() + "': " + ec.message());
  if (!std::filesystem::is_directory(dir, ec))
    throw IoError("output path '" + dir.string() + "' exists and is not a directory");
  const std::filesystem::path probe = dir / ".telltale-write-probe";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) throw IoError(errno_text("output directory is not writable:", dir));
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace telltale::io

namespace telltale::io {
void write_via_temporary(const std::filesystem::path& path,
                         const std::function<bool(const std::filesystem::path& tmp)>& write) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  // Keep the extension: OpenCASCADE writers pick nothing from it, but readers of a
  // half-written temp (there are none) would.
  const std::filesystem::path tmp =
      dir / ("." + path.stem().string() + ".tmp." + std::to_string(::getpid()) + path.extension().string());
  bool ok = false;
  try {
    ok = write(tmp);
  } catch (...) {
    ::unlink(tmp.c_str());
    throw;
  }
  if (!ok) {
    ::unlink(tmp.c_str());
    throw IoError("cannot write '" + path.string() + "'");
  }
  const int fd = ::open(tmp.c_str(), O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
  commit_temporary(tmp, path, dir);
}
}  // namespace telltale::io
