// SPDX-License-Identifier: GPL-3.0-or-later
// Small CSV tables (history.csv, stripes.csv, sections.csv, the verification report).
#pragma once
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace telltale::io {

/// A cell is text or a number; numbers are written with 10 significant digits and a
/// non-finite number is written as "nan"/"inf" only if the table allows it.
using CsvCell = std::variant<std::string, double, long long>;

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<CsvCell>> rows;
};

/// Text of the table (RFC 4180 quoting for text containing ',', '"' or a newline).
/// Throws IoError when a row has the wrong width or holds a non-finite number.
std::string to_csv(const CsvTable& table);
void write_csv(const std::filesystem::path& path, const CsvTable& table);

}  // namespace telltale::io
