// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/options.h"

#include <string>

#include "aero/options_table.h"

namespace telltale::aero {

Validator Options::validate(const std::string& prefix) const {
  Validator v;
  opt::check_fields(options_table(), *this, prefix, v);
  return v;
}

}  // namespace telltale::aero
