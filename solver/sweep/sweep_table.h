// SPDX-License-Identifier: GPL-3.0-or-later
// A finished sweep's table (DIR/sweep.json, docs/sweep-format.md) read back, and the
// curves of one figure against one axis: one curve per combination of the other axes'
// values, for the desktop application's sweep plot and for scripts.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace telltale::sweep {

struct TableRow {
  size_t index = 0;
  std::string status;
  std::vector<double> inputs;                  ///< one per axis
  std::vector<std::optional<double>> figures;  ///< one per figure (nullopt: none, or not a number)
  std::string reason;
};

struct TableData {
  std::vector<std::string> axes, figures;
  std::vector<TableRow> rows;
};

/// Reads sweep.json; throws io::IoError naming the file and what is wrong.
TableData read_table(const std::filesystem::path& path);

struct Curve {
  std::string label;  ///< the other axes' values, "wind.apparent_angle_deg = 25" ("" with one axis)
  std::vector<std::pair<double, double>> points;  ///< (axis value, figure value), by axis value
};

/// Figure `figure` against axis `axis` (indices into the table's lists): the rows with a
/// value, grouped by the values of the other axes, in the order the groups first appear.
std::vector<Curve> curves(const TableData& table, size_t axis, size_t figure);

}  // namespace telltale::sweep
