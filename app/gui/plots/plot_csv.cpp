// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/plots/plot_csv.h"

#include <exception>

namespace telltale::gui {

bool export_csv(const io::CsvTable& table, const QString& path, QString* error) {
  try {
    io::write_csv(path.toStdString(), table);
    return true;
  } catch (const std::exception& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
}

}  // namespace telltale::gui
