// SPDX-License-Identifier: GPL-3.0-or-later
// Recently opened projects, newest first, kept in QSettings ("recent/files").
#pragma once
#include <QString>
#include <QStringList>

namespace telltale::gui {

inline constexpr int kMaxRecentFiles = 8;

QStringList recent_files();
/// Moves `path` (made absolute) to the front; keeps at most kMaxRecentFiles.
void add_recent_file(const QString& path);

}  // namespace telltale::gui
