// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/json_reader.h"

#include <limits>
#include <set>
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

bool integer_value(const nlohmann::json& v, long long& out) {
  if (v.is_number_unsigned()) {
    // Above the range of long long: saturate, so that a range check refuses it (and the
    // message shows the value as written, never a wrapped one).
    const auto u = v.get<nlohmann::json::number_unsigned_t>();
    out = u > static_cast<unsigned long long>(std::numeric_limits<long long>::max())
              ? std::numeric_limits<long long>::max()
              : static_cast<long long>(u);
    return true;
  }
  if (!v.is_number_integer()) return false;
  out = v.get<long long>();
  return true;
}

std::string describe(const nlohmann::json& v) {
  if (v.is_number_float()) return "a fractional number " + v.dump();
  if (v.is_null()) return "null";
  // The value itself when short (a long string or array is named by its type and size).
  const std::string text = v.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (text.size() <= 40) return std::string(v.type_name()) + " " + text;
  if (v.is_array()) return "an array of " + std::to_string(v.size()) + " entries";
  if (v.is_object()) return "an object of " + std::to_string(v.size()) + " keys";
  return std::string("a ") + v.type_name() + " of " + std::to_string(text.size()) + " characters";
}

namespace {

// The DOM parser of nlohmann::json, with the JSON path of every value tracked, so that a
// number the parser cannot hold (1e400) and a duplicated key are refused with their path.
class PathSax {
 public:
  using json = nlohmann::json;
  explicit PathSax(json& root) : dom_(root, false) {}

  bool null() { return scalar(dom_.null()); }
  bool boolean(bool b) { return scalar(dom_.boolean(b)); }
  bool number_integer(json::number_integer_t x) { return scalar(dom_.number_integer(x)); }
  bool number_unsigned(json::number_unsigned_t x) { return scalar(dom_.number_unsigned(x)); }
  bool number_float(json::number_float_t x, const json::string_t& s) {
    return scalar(dom_.number_float(x, s));
  }
  bool string(json::string_t& s) { return scalar(dom_.string(s)); }
  bool binary(json::binary_t& b) { return scalar(dom_.binary(b)); }
  bool start_object(std::size_t n) { return open(false) && dom_.start_object(n); }
  bool start_array(std::size_t n) { return open(true) && dom_.start_array(n); }
  bool end_object() { return close(dom_.end_object()); }
  bool end_array() { return close(dom_.end_array()); }
  bool key(json::string_t& k) {
    Frame& f = frames_.back();
    if (!f.keys.insert(k).second) {
      f.key = k;
      problem_ = path() + ": duplicate key (the file gives it twice; which one is meant is ambiguous)";
      return false;
    }
    f.key = k;
    return dom_.key(k);
  }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& token, const Exception& ex) {
    position_ = position;
    if (ex.id == 406)  // number overflow
      problem_ = (path().empty() ? std::string("value") : path()) + " = " + token +
                 ", violated constraint: a finite number (|x| <= " + fmt(std::numeric_limits<double>::max()) +
                 ")";
    else
      exception_text_ = ex.what();
    syntax_ = ex.id != 406;
    return false;
  }

  std::string path() const {
    std::string p;
    for (const Frame& f : frames_) {
      if (f.array)
        p += "[" + std::to_string(f.index) + "]";
      else if (!f.key.empty())
        p += (p.empty() ? "" : ".") + f.key;
    }
    return p;
  }
  const std::string& problem() const { return problem_; }
  const std::string& exception_text() const { return exception_text_; }
  bool syntax() const { return syntax_; }
  std::size_t position() const { return position_; }

 private:
  struct Frame {
    bool array = false;
    std::size_t index = 0;
    std::string key;
    std::set<std::string> keys;
  };
  bool scalar(bool ok) {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return ok;
  }
  bool open(bool array) {
    if (frames_.size() >= kMaxJsonDepth) {
      problem_ = (path().empty() ? std::string("value") : path()) + ": nested deeper than " +
                 std::to_string(kMaxJsonDepth) +
                 " levels, violated constraint: depth <= " + std::to_string(kMaxJsonDepth);
      return false;
    }
    frames_.push_back(Frame{array, 0, {}, {}});
    return true;
  }
  bool close(bool ok) {
    frames_.pop_back();
    return scalar(ok);
  }

  nlohmann::detail::json_sax_dom_parser<json> dom_;
  std::vector<Frame> frames_;
  std::string problem_, exception_text_;
  bool syntax_ = false;
  std::size_t position_ = std::string::npos;
};

}  // namespace

nlohmann::json parse_json_text(const std::string& text, const std::string& source) {
  nlohmann::json doc;
  PathSax sax(doc);
  if (nlohmann::json::sax_parse(text, &sax)) return doc;
  if (!sax.syntax() && sax.position() == std::string::npos) throw IoError(source + ": " + sax.problem());
  int line = 0, col = 0;
  line_column(text, sax.position(), line, col);
  const std::string where = source + ":" + std::to_string(line) + ":" + std::to_string(col) + ": ";
  if (!sax.syntax()) throw IoError(where + sax.problem());
  std::string what = sax.exception_text();
  const auto pos = what.find("syntax error");
  if (pos != std::string::npos) what = what.substr(pos);
  throw IoError(where + "JSON " + what +
                (sax.position() >= text.size() ? " (the file looks truncated)" : ""));
}

const nlohmann::json JsonReader::kEmptyObject = nlohmann::json::object();

JsonReader::JsonReader(const nlohmann::json& node, std::string path, std::shared_ptr<Diagnostics> diag)
    : node_(&node), path_(std::move(path)), diag_(std::move(diag)) {
  if (!node_->is_object()) {
    error(path_ + " must be an object, found " + describe(*node_));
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
    error_at(key, "expected a number" + (unit.empty() ? "" : " [" + unit + "]") + ", found " + describe(*v));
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
  long long x = 0;
  if (!integer_value(*v, x)) {
    error_at(key, "expected an integer, found " + describe(*v));
    return fallback.value_or(lo);
  }
  if (x < lo || x > hi) {
    error(child_path(key) + " = " + v->dump() + ", violated constraint: " + std::to_string(lo) +
          " <= " + child_path(key) + " <= " + std::to_string(hi));
    return fallback.value_or(lo);
  }
  return static_cast<int>(x);
}

bool JsonReader::boolean(const std::string& key, std::optional<bool> fallback) {
  const nlohmann::json* v = lookup(key, !fallback);
  if (!v) return fallback.value_or(false);
  if (!v->is_boolean()) {
    error_at(key, "expected true or false, found " + describe(*v));
    return fallback.value_or(false);
  }
  return v->get<bool>();
}

std::string JsonReader::text(const std::string& key, std::optional<std::string> fallback) {
  const nlohmann::json* v = lookup(key, !fallback);
  if (!v) return fallback.value_or("");
  if (!v->is_string()) {
    error_at(key, "expected a string, found " + describe(*v));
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
    error_at(key, "expected an array of numbers, found " + describe(*v));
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
      error(p + ": expected a number, found " + describe((*v)[k]));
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
    error_at(key, "expected an array, found " + describe(*v));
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
