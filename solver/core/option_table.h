// SPDX-License-Identifier: GPL-3.0-or-later
// One table per options struct: each field's JSON key, label, unit, range, help and
// accessors, written ONCE. Validation (check_fields), the project reader and writer
// (io/option_json.h), the GUI property fields and the tables of docs/project-format.md
// all come from it, so that they cannot disagree. The default is not written here: it is
// what a value-initialised struct holds (Field::default_value).
#pragma once
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/types.h"
#include "core/validation.h"

namespace telltale::opt {

/// The spelling of an enum in the project file and the GUI, in display order.
template <typename E>
using EnumNames = std::vector<std::pair<E, std::string>>;

template <typename E>
std::string name_of(const EnumNames<E>& names, E e) {
  for (const auto& [v, n] : names)
    if (v == e) return n;
  return names.front().second;
}

template <typename E>
std::vector<std::string> names_only(const EnumNames<E>& names) {
  std::vector<std::string> out;
  for (const auto& p : names) out.push_back(p.second);
  return out;
}

/// The value spelled `s`; std::nullopt for an unknown spelling.
template <typename E>
std::optional<E> value_of(const EnumNames<E>& names, const std::string& s) {
  for (const auto& [v, n] : names)
    if (n == s) return v;
  return std::nullopt;
}

enum class Type {
  kNumber,
  kInteger,
  kBoolean,
  kEnum,            ///< a string of `choices`; the value is the index into them
  kOptionalNumber,  ///< a number or null (unset)
  kVec3,            ///< [x, y, z], each component in [lo, hi]
};

/// One field of struct S. get/set carry the value as a double (enum: choice index,
/// boolean: 0/1; std::nullopt = an unset optional). kVec3 uses get_vec / set_vec.
template <typename S>
struct Field {
  std::string key;    ///< JSON key inside the struct's object
  std::string label;  ///< GUI label
  Type type = Type::kNumber;
  std::string unit;  ///< "m", "deg", "m/s", ... ("" = dimensionless)
  double lo = 0.0;
  double hi = 0.0;
  std::string help;                  ///< one line: what it is (docs "meaning", GUI tooltip)
  std::vector<std::string> choices;  ///< kEnum (and booleans spelled as strings)
  std::function<std::optional<double>(const S&)> get;
  std::function<void(S&, std::optional<double>)> set;
  std::function<Vec3(const S&)> get_vec;
  std::function<void(S&, const Vec3&)> set_vec;

  /// The value of a default-constructed S.
  std::optional<double> default_value() const { return get ? get(S{}) : std::nullopt; }
  Vec3 default_vec() const { return get_vec ? get_vec(S{}) : Vec3::Zero(); }
  bool is_integral() const { return type == Type::kInteger || type == Type::kEnum || type == Type::kBoolean; }
  /// " m" for messages (empty when dimensionless).
  std::string unit_suffix() const { return unit.empty() ? std::string() : " " + unit; }
};

template <typename S>
using Table = std::vector<Field<S>>;

/// The entry with `key` (nullptr if none).
template <typename S>
const Field<S>* find(const Table<S>& table, const std::string& key) {
  for (const auto& f : table)
    if (f.key == key) return &f;
  return nullptr;
}

namespace detail {
template <typename S, typename Ref>
using MemberOf = std::remove_reference_t<decltype(std::declval<Ref>()(std::declval<S&>()))>;
}  // namespace detail

/// A number, integer or boolean reached by `ref(s) -> member&` (a generic lambda, so the
/// same accessor serves const and non-const structs).
template <typename S, typename Ref>
Field<S> scalar(std::string key, std::string label, std::string unit, double lo, double hi, std::string help,
                Ref ref) {
  using T = detail::MemberOf<S, Ref>;
  Field<S> f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.unit = std::move(unit);
  f.lo = lo;
  f.hi = hi;
  f.help = std::move(help);
  if constexpr (std::is_same_v<T, bool>) {
    f.type = Type::kBoolean;
    f.lo = 0;
    f.hi = 1;
  } else if constexpr (std::is_integral_v<T>) {
    f.type = Type::kInteger;
  } else if constexpr (std::is_same_v<T, std::optional<double>>) {
    f.type = Type::kOptionalNumber;
  } else {
    f.type = Type::kNumber;
  }
  f.get = [ref](const S& s) -> std::optional<double> {
    if constexpr (std::is_same_v<T, std::optional<double>>)
      return ref(s);
    else
      return static_cast<double>(ref(s));
  };
  f.set = [ref](S& s, std::optional<double> v) {
    if constexpr (std::is_same_v<T, std::optional<double>>)
      ref(s) = v;
    else if constexpr (std::is_same_v<T, bool>)
      ref(s) = v.value_or(0.0) != 0.0;
    else if constexpr (std::is_integral_v<T>)
      ref(s) = static_cast<T>(std::lround(v.value_or(0.0)));
    else
      ref(s) = v.value_or(0.0);
  };
  return f;
}

/// An enum spelled by `names`; the value is the index into `names` (which must outlive
/// the table: the spelling tables are namespace-scope constants).
template <typename S, typename E, typename Ref>
Field<S> enumeration(std::string key, std::string label, const EnumNames<E>& names, std::string help,
                     Ref ref) {
  Field<S> f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.type = Type::kEnum;
  f.lo = 0;
  f.hi = static_cast<double>(names.size()) - 1;
  f.help = std::move(help);
  f.choices = names_only(names);
  f.get = [ref, &names](const S& s) -> std::optional<double> {
    for (size_t k = 0; k < names.size(); ++k)
      if (names[k].first == ref(s)) return static_cast<double>(k);
    return -1.0;  // not a value of the enum: refused by check_fields
  };
  f.set = [ref, &names](S& s, std::optional<double> v) {
    const long k = std::lround(v.value_or(0.0));
    if (k >= 0 && k < static_cast<long>(names.size())) ref(s) = names[static_cast<size_t>(k)].first;
  };
  return f;
}

/// A point [x, y, z] [unit], each component in [lo, hi].
template <typename S, typename Ref>
Field<S> vec3(std::string key, std::string label, std::string unit, double lo, double hi, std::string help,
              Ref ref) {
  Field<S> f;
  f.key = std::move(key);
  f.label = std::move(label);
  f.type = Type::kVec3;
  f.unit = std::move(unit);
  f.lo = lo;
  f.hi = hi;
  f.help = std::move(help);
  f.get_vec = [ref](const S& s) { return Vec3(ref(s)); };
  f.set_vec = [ref](S& s, const Vec3& v) { ref(s) = v; };
  return f;
}

/// Range-checks every field of `s` against its table; paths are prefix + key.
/// Message: "prefix.key = value unit, violated constraint: lo unit <= prefix.key <= hi unit".
template <typename S>
void check_fields(const Table<S>& table, const S& s, const std::string& prefix, Validator& v) {
  for (const auto& f : table) {
    const std::string path = prefix + f.key;
    if (f.type == Type::kVec3) {
      const Vec3 p = f.get_vec(s);
      for (int k = 0; k < 3; ++k)
        v.in_range(path + "[" + std::to_string(k) + "]", p[k], f.lo, f.hi, f.unit_suffix());
      continue;
    }
    const std::optional<double> x = f.get(s);
    if (f.type == Type::kBoolean || (f.type == Type::kOptionalNumber && !x)) continue;
    if (f.type == Type::kEnum) {
      v.require(*x >= 0.0, path + " = " + std::to_string(static_cast<int>(*x)) +
                               ", violated constraint: one of the " + std::to_string(f.choices.size()) +
                               " values of the field");
      continue;
    }
    v.in_range(path, *x, f.lo, f.hi, f.unit_suffix());
  }
}

}  // namespace telltale::opt
