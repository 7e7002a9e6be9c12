// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/options.h"

#include <string>

#include "aero/options_table.h"

namespace telltale::aero {

Validator Options::validate(const std::string& prefix) const {
  Validator v;
  opt::check_fields(options_table(), *this, prefix, v);
  // One layer is no volume to cut a plane from (aero/flow_survey.h): 0 (none) or at least 2.
  const std::string levels = prefix + "flow_survey_volume_levels";
  v.require(flow_survey_volume_levels != 1,
            levels + " = 1, violated constraint: " + levels + " = 0 or 2 <= " + levels + " <= 64");
  return v;
}

}  // namespace telltale::aero
