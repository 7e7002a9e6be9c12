// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/plots/plot_csv.h"

#include <exception>
#include <filesystem>
#include <string>

#include "io/atomic_file.h"
#include "io/output_folder.h"

namespace telltale::gui {

bool export_csv(const io::CsvTable& table, const QString& path, QString* error) {
  try {
    const std::filesystem::path file(path.toStdString());  // never into a folder a run is writing
    const std::string in_use = io::folder_in_use(file.parent_path().empty() ? "." : file.parent_path());
    if (!in_use.empty()) throw io::IoError("cannot write '" + path.toStdString() + "': " + in_use);
    io::write_csv(path.toStdString(), table);
    return true;
  } catch (const std::exception& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
}

}  // namespace telltale::gui
