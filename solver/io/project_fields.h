// SPDX-License-Identifier: GPL-3.0-or-later
// A field table (core/option_table.h) read from, and written to, one JSON object of the
// project file, and its rows in docs/project-format.md. The reader checks each value
// against the same range as the struct's validate(), with the JSON path in the message.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "core/option_table.h"
#include "io/json_reader.h"

namespace telltale::io {

/// Index of the enum field's value (0 when not a value of the enum).
template <typename S>
size_t choice_index(const opt::Field<S>& f, const S& s) {
  const long k = std::lround(f.get(s).value_or(0.0));
  return k >= 0 && k < static_cast<long>(f.choices.size()) ? static_cast<size_t>(k) : 0;
}

/// Reads every field of `table` from `r` into `s`; absent keys keep the value `s` holds.
template <typename S>
void read_fields(JsonReader& r, const opt::Table<S>& table, S& s) {
  for (const auto& f : table) {
    switch (f.type) {
      case opt::Type::kNumber:
        f.set(s, r.number(f.key, f.lo, f.hi, f.unit, f.get(s).value_or(f.lo)));
        break;
      case opt::Type::kInteger:
        f.set(s, r.integer(f.key, static_cast<int>(f.lo), static_cast<int>(f.hi),
                           static_cast<int>(std::lround(f.get(s).value_or(f.lo)))));
        break;
      case opt::Type::kBoolean:
        f.set(s, r.boolean(f.key, f.get(s).value_or(0.0) != 0.0) ? 1.0 : 0.0);
        break;
      case opt::Type::kEnum: {
        const std::string name = r.choice(f.key, f.choices, f.choices[choice_index(f, s)]);
        const auto it = std::find(f.choices.begin(), f.choices.end(), name);
        f.set(s, static_cast<double>(it == f.choices.end() ? 0 : it - f.choices.begin()));
        break;
      }
      case opt::Type::kOptionalNumber:
        if (!r.has(f.key) || r.node().at(f.key).is_null())
          r.skip(f.key);  // null or absent: unset
        else
          f.set(s, r.number(f.key, f.lo, f.hi, f.unit));
        break;
      case opt::Type::kVec3: {
        const Vec3 d = f.get_vec(s);
        const auto v = r.numbers(f.key, f.lo, f.hi, f.unit, 3, 3, std::vector<double>{d.x(), d.y(), d.z()});
        if (v.size() == 3) f.set_vec(s, Vec3(v[0], v[1], v[2]));
        break;
      }
    }
  }
}

/// Writes every field of `table` (defaults included) into `j`, in table order.
template <typename S>
void write_fields(const opt::Table<S>& table, const S& s, nlohmann::ordered_json& j) {
  for (const auto& f : table) {
    switch (f.type) {
      case opt::Type::kNumber:
        j[f.key] = *f.get(s);
        break;
      case opt::Type::kInteger:
        j[f.key] = static_cast<int>(std::lround(*f.get(s)));
        break;
      case opt::Type::kBoolean:
        j[f.key] = *f.get(s) != 0.0;
        break;
      case opt::Type::kEnum:
        j[f.key] = f.choices[choice_index(f, s)];
        break;
      case opt::Type::kOptionalNumber: {
        const auto v = f.get(s);
        j[f.key] = v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
        break;
      }
      case opt::Type::kVec3: {
        const Vec3 p = f.get_vec(s);
        j[f.key] = nlohmann::ordered_json::array({p.x(), p.y(), p.z()});
        break;
      }
    }
  }
}

template <typename S>
nlohmann::ordered_json fields_json(const opt::Table<S>& table, const S& s) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  write_fields(table, s, j);
  return j;
}

/// A number as the docs write it: %g with the exponent shortened (1e-06 -> 1e-6).
std::string doc_number(double x);

/// The docs row "| `key` | type | unit | range / values | default | meaning |" of each
/// field, keys prefixed by `key_prefix` (e.g. "gradient."), one per line.
template <typename S>
std::string markdown_rows(const opt::Table<S>& table, const std::string& key_prefix = "") {
  std::string out;
  for (const auto& f : table) {
    std::string type, range, def;
    switch (f.type) {
      case opt::Type::kNumber:
      case opt::Type::kInteger:
      case opt::Type::kOptionalNumber:
        type = f.type == opt::Type::kInteger ? "integer" : "number";
        if (f.type == opt::Type::kOptionalNumber) type += " or null";
        range = doc_number(f.lo) + " .. " + doc_number(f.hi);
        def = f.default_value() ? doc_number(*f.default_value()) : "null";
        break;
      case opt::Type::kBoolean:
        type = "boolean";
        def = f.default_value().value_or(0.0) != 0.0 ? "true" : "false";
        break;
      case opt::Type::kEnum:
        type = "string";
        for (const auto& c : f.choices) range += (range.empty() ? "`\"" : ", `\"") + c + "\"`";
        def = "`\"" + f.choices[choice_index(f, S{})] + "\"`";
        break;
      case opt::Type::kVec3: {
        type = "[x, y, z]";
        range = "each " + doc_number(f.lo) + " .. " + doc_number(f.hi);
        const Vec3 d = f.default_vec();
        def = "[" + doc_number(d.x()) + ", " + doc_number(d.y()) + ", " + doc_number(d.z()) + "]";
        break;
      }
    }
    for (const std::string& cell : {"`" + key_prefix + f.key + "`", type, f.unit, range, def, f.help})
      out += cell.empty() ? "| " : "| " + cell + " ";
    out += "|\n";
  }
  return out;
}

}  // namespace telltale::io
