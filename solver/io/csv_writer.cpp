// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/csv_writer.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "io/atomic_file.h"

namespace telltale::io {
namespace {

std::string quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += (c == '"') ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string cell_text(const CsvCell& c, size_t row, size_t col) {
  if (const auto* s = std::get_if<std::string>(&c)) return quote(*s);
  if (const auto* i = std::get_if<long long>(&c)) return std::to_string(*i);
  const double x = std::get<double>(c);
  if (!std::isfinite(x))
    throw IoError("CSV row " + std::to_string(row + 1) + " column " + std::to_string(col + 1) +
                  " is not finite");
  std::ostringstream os;
  os << std::setprecision(10) << x;
  return os.str();
}

}  // namespace

std::string to_csv(const CsvTable& t) {
  std::ostringstream os;
  for (size_t c = 0; c < t.header.size(); ++c) os << (c ? "," : "") << quote(t.header[c]);
  os << "\n";
  for (size_t r = 0; r < t.rows.size(); ++r) {
    if (t.rows[r].size() != t.header.size())
      throw IoError("CSV row " + std::to_string(r + 1) + " has " + std::to_string(t.rows[r].size()) +
                    " cells, header has " + std::to_string(t.header.size()));
    for (size_t c = 0; c < t.rows[r].size(); ++c) os << (c ? "," : "") << cell_text(t.rows[r][c], r, c);
    os << "\n";
  }
  return os.str();
}

void write_csv(const std::filesystem::path& path, const CsvTable& table) {
  write_file_atomic(path, to_csv(table));
}

}  // namespace telltale::io
