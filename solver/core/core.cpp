// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/types.h"
#include "telltale/version.h"
namespace telltale {
const char* version() {
  return kVersion;
}
}  // namespace telltale
