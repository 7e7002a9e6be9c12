// SPDX-License-Identifier: GPL-3.0-or-later
#include "sweep/sweep_table.h"

#include <algorithm>
#include <map>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "io/json_reader.h"
#include "sweep/sweep_file.h"

namespace telltale::sweep {

TableData read_table(const std::filesystem::path& path) {
  const nlohmann::json doc = io::parse_json_text(io::read_file(path), path.string());
  auto fail = [&](const std::string& what) { throw io::IoError(path.string() + ": " + what); };
  if (!doc.is_object() || doc.value("format", "") != "telltale-sweep-table")
    fail("not a sweep table (expected \"format\": \"telltale-sweep-table\")");
  if (doc.value("version", 0) != 1) fail("version: this build reads sweep table version 1");
  TableData t;
  for (const char* key : {"axes", "figures"}) {
    if (!doc.contains(key) || !doc[key].is_array()) fail(std::string(key) + ": expected an array of paths");
    for (const auto& p : doc[key]) {
      if (!p.is_string()) fail(std::string(key) + ": expected strings");
      (std::string(key) == "axes" ? t.axes : t.figures).push_back(p.get<std::string>());
    }
  }
  if (!doc.contains("cases") || !doc["cases"].is_array()) fail("cases: expected an array");
  for (const auto& c : doc["cases"]) {
    TableRow r;
    if (!c.is_object() || !c.contains("inputs") || !c["inputs"].is_object())
      fail("cases: expected objects with inputs");
    r.index = c.value("case", static_cast<size_t>(0));
    r.status = c.value("status", "");
    r.reason = c.value("reason", "");
    for (const auto& a : t.axes) {
      const auto it = c["inputs"].find(a);
      if (it == c["inputs"].end() || !it->is_number())
        fail("case " + std::to_string(r.index) + ": no input " + a);
      r.inputs.push_back(it->get<double>());
    }
    const nlohmann::json figs =
        c.contains("figures") && c["figures"].is_object() ? c["figures"] : nlohmann::json::object();
    for (const auto& f : t.figures) {
      const auto it = figs.find(f);
      r.figures.push_back(it != figs.end() && it->is_number() ? std::optional<double>(it->get<double>())
                                                              : std::nullopt);
    }
    t.rows.push_back(std::move(r));
  }
  return t;
}

std::vector<Curve> curves(const TableData& table, size_t axis, size_t figure) {
  std::vector<Curve> out;
  if (axis >= table.axes.size() || figure >= table.figures.size()) return out;
  std::map<std::vector<double>, size_t> group;
  for (const auto& r : table.rows) {
    if (!r.figures[figure]) continue;
    std::vector<double> key;
    std::string label;
    for (size_t a = 0; a < table.axes.size(); ++a) {
      if (a == axis) continue;
      key.push_back(r.inputs[a]);
      label += (label.empty() ? "" : ", ") + table.axes[a] + " = " + exact_number(r.inputs[a]);
    }
    auto [it, fresh] = group.emplace(key, out.size());
    if (fresh) out.push_back({label, {}});
    out[it->second].points.emplace_back(r.inputs[axis], *r.figures[figure]);
  }
  for (auto& c : out) std::stable_sort(c.points.begin(), c.points.end());
  return out;
}

}  // namespace telltale::sweep
