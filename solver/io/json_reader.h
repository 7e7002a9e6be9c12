// SPDX-License-Identifier: GPL-3.0-or-later
// A path-aware reader over nlohmann::json for the project file: every read names its
// JSON path ("sails[1].plan.luff_m"), checks type and range, and records which keys it
// consumed so that unknown keys are REPORTED (as warnings), never silently dropped.
#pragma once
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace telltale::io {

/// Problems found while reading one document.
struct Diagnostics {
  std::vector<std::string> errors;    ///< the document is refused if any
  std::vector<std::string> warnings;  ///< e.g. unknown keys, migrations applied
};

/// Deepest nesting of arrays and objects a document may have (the project file needs 6).
inline constexpr std::size_t kMaxJsonDepth = 64;

/// Parses JSON text; a syntax error throws IoError "<source>:<line>:<column>: ...", and so
/// do a number no double holds (1e400: with its JSON path), a key given twice in one object
/// and nesting deeper than kMaxJsonDepth.
nlohmann::json parse_json_text(const std::string& text, const std::string& source_name);

/// An integer of any JSON size as long long (above its range: saturated, so that a range
/// check refuses it; never wrapped); false for anything that is not an integer.
bool integer_value(const nlohmann::json& v, long long& out);
/// "string \"obj\"", "number 5", "a fractional number 2.5", "array [1,2]", "an object
/// of 12 keys": the value found, for "expected ..., found ..." messages.
std::string describe(const nlohmann::json& v);

/// A view on one JSON object at `path`. Children share the Diagnostics.
class JsonReader {
 public:
  JsonReader(const nlohmann::json& node, std::string path, std::shared_ptr<Diagnostics> diag);
  ~JsonReader();  // reports the keys of this object nobody read
  JsonReader(const JsonReader&) = delete;
  JsonReader& operator=(const JsonReader&) = delete;
  JsonReader(JsonReader&&) = default;

  bool has(const std::string& key) const;
  /// Number in [lo, hi]; `fallback` when absent (nullopt = required).
  double number(const std::string& key, double lo, double hi, const std::string& unit,
                std::optional<double> fallback = std::nullopt);
  int integer(const std::string& key, int lo, int hi, std::optional<int> fallback = std::nullopt);
  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string text(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  /// Text that must be one of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     std::optional<std::string> fallback = std::nullopt);
  /// Array of numbers, each in [lo, hi], with size in [min_size, max_size].
  std::vector<double> numbers(const std::string& key, double lo, double hi, const std::string& unit,
                              size_t min_size, size_t max_size,
                              std::optional<std::vector<double>> fallback = std::nullopt);
  /// Child object (an empty object when absent and optional).
  JsonReader object(const std::string& key, bool required = false);
  /// Child objects of an array; a missing array gives none (or an error when required).
  std::vector<JsonReader> objects(const std::string& key, size_t min_size, size_t max_size,
                                  bool required = false);
  /// Marks a key as read without interpreting it (e.g. free-text "notes").
  void skip(const std::string& key);

  void error(const std::string& message) const;
  void error_at(const std::string& key, const std::string& message) const;
  const std::string& path() const { return path_; }
  std::string child_path(const std::string& key) const;
  const std::shared_ptr<Diagnostics>& diagnostics() const { return diag_; }
  const nlohmann::json& node() const { return *node_; }

 private:
  const nlohmann::json* lookup(const std::string& key, bool required);
  const nlohmann::json* node_;
  std::string path_;
  std::shared_ptr<Diagnostics> diag_;
  std::set<std::string> used_;
  bool moved_from_ = false;
  static const nlohmann::json kEmptyObject;
};

}  // namespace telltale::io
