// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/json_reader.h"

#include <sstream>

#include "io/atomic_file.h"

namespace telltale::io {
namespace {

std::string fmt(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

// nlohmann reports a byte offset; users want line and column.
void line_column(const std::string& text, size_t byte, int& line, int& col) {
  line = 1;
  col = 1;
  for (size_t k = 0; k < text.size() && k + 1 < byte; ++k) {
    if (text[k] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
}

}  // namespace

const nlohmann::json JsonReader::kEmptyObject = nlohmann::json::object();

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    int line = 0, col = 0;
    line_column(text, e.byte, line, col);
    std::string what = e.what();
    const auto pos = what.find("syntax error");
    if (pos != std::string::npos) what = what.substr(pos);
    throw IoError(source + ":" + std::to_string(line) + ":" + std::to_string(col) + ": JSON " + what +
                  (e.byte >= text.size() ? " (the file looks truncated)" : ""));
  }
}

JsonReader::JsonReader(const nlohmann::json& node, std::string path, std::shared_ptr<Diagnostics> diag)
    : node_(&node), path_(std::move(path)), diag_(std::move(diag)) {
  if (!node_->is_object()) {
    error(path_ + " must be an object, found " + std::string(node_->type_name()));
    node_ = &kEmptyObject;
  }
}

JsonReader::~JsonReader() {
  if (!diag_ || !node_) return;
  for (auto it = node_->begin(); it != node_->end(); ++it)
    if (!used_.count(it.key()))
      diag_->warnings.push_back("unknown key '" + child_path(it.key()) + "' ignored");
  diag_.reset();
}

std::string JsonReader::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool JsonReader::has(const std::string& key) const {
  return node_->contains(key);
}

void JsonReader::error(const std::string& m) const {
  diag_->errors.push_back(m);
}
void JsonReader::error_at(const std::string& key, const std::string& m) const {
  diag_->errors.push_back(child_path(key) + ": " + m);
}
void JsonReader::skip(const std::string& key) {
  used_.insert(key);
}

const nlohmann::json* JsonReader::lookup(const std::string& key, bool required) {
  used_.insert(key);
  const auto it = node_->find(key);
  if (it == node_->end()) {
    if (required) error_at(key, "required key is missing");
    return nullptr;
  }
  return &*it;
}

double JsonReader::number(const std::string& key, double lo, double hi, const std::string& unit,
                          std::optional<double> fallback) {
  const nlohmann::json* v = lookup(key, !fallback);
  if (!v) return fallback.value_or(lo);
  if (!v->is_number()) {
    error_at(key,
             "expected a number" + (unit.empty() ? "" : " [" + unit + "]") + ", found " + v->type_name());
    return fallback.value_or(lo);
  }
  const double x = v->get<double>();
  if (!(x >= lo && x <= hi)) {
    const std::string u = unit.empty() ? "" : " " + unit;
    error(child_path(key) + " = " + fmt(x) + u + ", violated constraint: " + fmt(lo) + u +
          " <= " + child_path(key) + " <= " + fmt(hi) + u);
    return fallback.value_or(lo);
  }
  return x;
}

int JsonReader::integer(const std::string& key, int lo, int hi, std::optional<int> fallback) {
  const nlohmann::json* v = lookup(key, !fallback);
  if (!v) return fallback.value_or(lo);
  if (!v->is_number_integer()) {
    error_at(key, std::string("expected an integer, found ") +
                      (v->is_number() ? "a fractional number" : v->type_name()));
    return fallback.value_or(lo);
  }
  const long long x = v->get<long long>();
  if (x < lo || x > hi) {
    error(child_path(key) + " = " + std::to_string(x) + ", violated constraint: " + std::to_string(lo) +
          " <= " + child_path(key) + " <= " + std::to_string(hi));
    return fallback.value_or(lo);
  }
  return static_cast<int>(x);
}

bool JsonReader::boolean(const std::string& key, std::optional<bool> fallback) {
  const nlohmann::json* v = lookup(key, !fallback);
  if (!v) return fallback.value_or(false);
  if (!v->is_boolean()) {
    error_at(key, std::string("expected true or false, found ") + v->type_name());
    return fallback.value_or(false);
  }
  return v->get<bool>();
}

std::string JsonReader::text(const std::string& key, std::optional<std::string> fallback) {
  const nlohmann::json* v = lookup(key, !fallback);
  if (!v) return fallback.value_or("");
  if (!v->is_string()) {
    error_at(key, std::string("expected a string, found ") + v->type_name());
    return fallback.value_or("");
  }
  return v->get<std::string>();
}

std::string JsonReader::choice(const std::string& key, const std::vector<std::string>& choices,
                               std::optional<std::string> fallback) {
  const bool present = has(key);
  const std::string s = text(key, fallback);
  if (!present && fallback) return s;
  for (const auto& c : choices)
    if (s == c) return s;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + ("\"" + c + "\"");
  error(child_path(key) + " = \"" + s + "\", violated constraint: one of " + list);
  return choices.front();
}

std::vector<double> JsonReader::numbers(const std::string& key, double lo, double hi, const std::string& unit,
                                        size_t min_size, size_t max_size,
                                        std::optional<std::vector<double>> fallback) {
  const nlohmann::json* v = lookup(key, !fallback);
  if (!v) return fallback.value_or(std::vector<double>{});
  if (!v->is_array()) {
    error_at(key, std::string("expected an array of numbers, found ") + v->type_name());
    return fallback.value_or(std::vector<double>{});
  }
  if (v->size() < min_size || v->size() > max_size)
    error(child_path(key) + " has " + std::to_string(v->size()) + " entries, violated constraint: " +
          std::to_string(min_size) + " <= size <= " + std::to_string(max_size));
  std::vector<double> out;
  const std::string u = unit.empty() ? "" : " " + unit;
  for (size_t k = 0; k < v->size(); ++k) {
    const std::string p = child_path(key) + "[" + std::to_string(k) + "]";
    if (!(*v)[k].is_number()) {
      error(p + ": expected a number, found " + (*v)[k].type_name());
      continue;
    }
    const double x = (*v)[k].get<double>();
    if (!(x >= lo && x <= hi))
      error(p + " = " + fmt(x) + u + ", violated constraint: " + fmt(lo) + u + " <= " + p + " <= " + fmt(hi) +
            u);
    out.push_back(x);
  }
  return out;
}

JsonReader JsonReader::object(const std::string& key, bool required) {
  const nlohmann::json* v = lookup(key, required);
  if (!v) return JsonReader(kEmptyObject, child_path(key), diag_);
  return JsonReader(*v, child_path(key), diag_);
}

std::vector<JsonReader> JsonReader::objects(const std::string& key, size_t min_size, size_t max_size,
                                            bool required) {
  std::vector<JsonReader> out;
  const nlohmann::json* v = lookup(key, required);
  if (!v) return out;
  if (!v->is_array()) {
    error_at(key, std::string("expected an array, found ") + v->type_name());
    return out;
  }
  if (v->size() < min_size || v->size() > max_size)
    error(child_path(key) + " has " + std::to_string(v->size()) + " entries, violated constraint: " +
          std::to_string(min_size) + " <= size <= " + std::to_string(max_size));
  out.reserve(v->size());
  for (size_t k = 0; k < v->size(); ++k)
    out.emplace_back((*v)[k], child_path(key) + "[" + std::to_string(k) + "]", diag_);
  return out;
}

}  // namespace telltale::io
