// SPDX-License-Identifier: GPL-3.0-or-later
// Every plot and table exports what it shows to CSV (io::write_csv, atomic).
#pragma once
#include <QString>

#include "io/csv_writer.h"

namespace telltale::gui {

/// A widget whose content is a table.
class CsvSource {
 public:
  virtual ~CsvSource() = default;
  virtual io::CsvTable csv_table() const = 0;
};

/// Writes `table` to `path`; false with the io layer's message in `error`.
bool export_csv(const io::CsvTable& table, const QString& path, QString* error = nullptr);

}  // namespace telltale::gui
