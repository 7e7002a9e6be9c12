// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/recent_files.h"

#include <QFileInfo>
#include <QSettings>

namespace telltale::gui {

namespace {
const QString kKey = QStringLiteral("recent/files");
}

QStringList recent_files() {
  return QSettings().value(kKey).toStringList();
}

void add_recent_file(const QString& path) {
  const QString abs = QFileInfo(path).absoluteFilePath();
  QStringList list = recent_files();
  list.removeAll(abs);
  list.prepend(abs);
  while (list.size() > kMaxRecentFiles) list.removeLast();
  QSettings().setValue(kKey, list);
}

}  // namespace telltale::gui
