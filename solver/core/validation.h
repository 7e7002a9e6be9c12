// SPDX-License-Identifier: GPL-3.0-or-later
// Self-validating options: every check names the field, the value and the limit.
#pragma once
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace telltale {

/// Thrown at the library boundary when a case or option set is invalid.
class ValidationError : public std::runtime_error {
 public:
  explicit ValidationError(const std::vector<std::string>& problems)
      : std::runtime_error(join(problems)), problems_(problems) {}
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  static std::string join(const std::vector<std::string>& p) {
    std::string s = "Invalid configuration:";
    for (const auto& m : p) s += "\n  " + m;
    return s;
  }
  std::vector<std::string> problems_;
};

/// Collects problems; `throw_if_any()` raises a ValidationError listing all of them.
class Validator {
 public:
  /// Checks lo <= value <= hi (and finite). Message: "field = value, violated constraint: lo <= field <= hi".
  void in_range(const std::string& field, double value, double lo, double hi, const std::string& unit = "") {
    if (!std::isfinite(value) || value < lo || value > hi) {
      std::ostringstream os;
      os << field << " = " << value << unit << ", violated constraint: " << lo << unit << " <= " << field
         << " <= " << hi << unit;
      problems_.push_back(os.str());
    }
  }
  void positive(const std::string& field, double value, const std::string& unit = "") {
    if (!std::isfinite(value) || value <= 0.0) {
      std::ostringstream os;
      os << field << " = " << value << unit << ", violated constraint: " << field << " > 0";
      problems_.push_back(os.str());
    }
  }
  void require(bool ok, const std::string& message) {
    if (!ok) problems_.push_back(message);
  }
  void merge(const Validator& other) {
    problems_.insert(problems_.end(), other.problems_.begin(), other.problems_.end());
  }
  bool ok() const { return problems_.empty(); }
  const std::vector<std::string>& problems() const { return problems_; }
  std::string message() const { return ok() ? std::string() : ValidationError(problems_).what(); }
  void throw_if_any() const {
    if (!ok()) throw ValidationError(problems_);
  }

 private:
  std::vector<std::string> problems_;
};

}  // namespace telltale
