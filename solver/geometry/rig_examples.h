// SPDX-License-Identifier: GPL-3.0-or-later
// Example rigs that show the SailPlan covers the usual sail plans: a masthead sloop
// (main + overlapping genoa) and a ketch (jib + main + mizzen). Dimensions are
// typical of a 12 m cruiser-racer and a 20 m ketch; they are illustrations, not data.
#pragma once
#include "geometry/sail.h"

namespace telltale::geometry {

/// Mainsail on a vertical mast at X = 0 and a 150% genoa tacked 4.5 m forward, its
/// clew 2 m aft of the mast (overlap). Port tack, upright.
Rig masthead_sloop_rig();

/// Jib, main (mast at X = 0) and a mizzen on a second mast 7 m aft. Port tack, upright.
Rig ketch_rig();

}  // namespace telltale::geometry
