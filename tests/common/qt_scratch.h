// SPDX-License-Identifier: GPL-3.0-or-later
// tests/common/scratch.h for the Qt tests: the scratch folder as a QDir, and Qt's per-user
// folders (QSettings: recent files, the speed unit; QStandardPaths: an untitled document's
// autosave) moved into it, so parallel test processes neither share them nor touch the
// user's own.
#pragma once
#include <QByteArray>
#include <QDir>
#include <QString>
#include <filesystem>
#include <string>

#include "tests/common/scratch.h"

namespace telltale::tests {

/// scratch_dir(name) as a QDir (QDir::filePath, QDir::path).
inline QDir scratch_qdir(const std::string& name) {
  return QDir(QString::fromStdString(scratch_dir(name).string()));
}

/// XDG_CONFIG_HOME, XDG_DATA_HOME, XDG_CACHE_HOME and XDG_STATE_HOME in this process's
/// scratch folder "user". Call before the QApplication exists and before any QSettings
/// (QSettings reads its folder once); processes started later inherit them.
inline void use_scratch_user_folders() {
  const std::filesystem::path user = scratch_dir("user");
  const std::pair<const char*, const char*> folders[] = {{"XDG_CONFIG_HOME", "config"},
                                                         {"XDG_DATA_HOME", "data"},
                                                         {"XDG_CACHE_HOME", "cache"},
                                                         {"XDG_STATE_HOME", "state"}};
  for (const auto& [variable, sub] : folders) {
    std::filesystem::create_directories(user / sub);
    qputenv(variable, QByteArray::fromStdString((user / sub).string()));
  }
}

}  // namespace telltale::tests
