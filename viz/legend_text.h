// SPDX-License-Identifier: GPL-3.0-or-later
// The 3-D view's legend (viz/overlays.h draws it in the upper left): what the line colours,
// the force arrows, the wind arrow and the mast mean, and each sail's force. Compact by
// default (six lines for a run with the boundary layer and the mast, against eleven in
// full), so that the sails fitted under it stand larger; View > Full legend spells out
// every line.
#pragma once
#include <string>

#include "viz/overlay_content.h"

namespace telltale::viz {

struct OverlayVisibility;

/// The legend for `content` with the layers `vis` shows; `section_fraction` < 0 when no
/// section is drawn. Empty when the legend is off or there is nothing to explain.
std::string legend_text(const OverlayContent& content, const OverlayVisibility& vis, double section_fraction);

}  // namespace telltale::viz
