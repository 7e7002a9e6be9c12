// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the readers of the project-file sections.
#pragma once
#include "io/json_reader.h"
#include "io/project.h"
#include "io/project_enums.h"

namespace telltale::io::detail {

/// An enum by its project-file name; `required` makes a missing key an error.
template <typename E>
E read_enum(JsonReader& r, const std::string& key, const EnumNames<E>& names, E fallback,
            bool required = false) {
  if (required && !r.has(key)) {
    r.text(key);  // reports "required key is missing"
    return fallback;
  }
  return value_of(names, r.choice(key, names_only(names), name_of(names, fallback)));
}

coupling::SailCase read_sail(JsonReader r);
void read_settings(JsonReader& root, Project& p);  ///< trim, wind, aero, coupling, pressure, outputs

}  // namespace telltale::io::detail
