// SPDX-License-Identifier: GPL-3.0-or-later
// THE centre of effort (one definition for summary.json, the run's loads and the GUI's
// marker; docs/architecture.md "Definitions").
#pragma once
#include <vector>

#include "core/types.h"

namespace telltale::geometry {

/// The centre of effort of a force system with resultant `force` and moment `moment`
/// about the GFF origin: the point where its central axis (the line about whose points
/// the moment is parallel to the force, through r0 = F x M / |F|^2) crosses the plane
/// Y = plane_y_m. The plane is the area-weighted mean Y of the panel centres of all the
/// rig's sails (centre_of_effort_plane_y_m), so a sail's CE lies inside its camber,
/// near mid-chord, and every sail of a rig is measured in the same plane. NaN
/// components when |F| is zero or F has no Y component (the axis misses the plane).
Vec3 centre_of_effort_gff_m(const Vec3& force, const Vec3& moment, double plane_y_m);

/// The plane of the centre of effort: sum(A_p y_p) / sum(A_p) over the panels of all
/// sails (area and centre of each panel); 0 without area.
double centre_of_effort_plane_y_m(const std::vector<double>& panel_area_m2,
                                  const std::vector<Vec3>& panel_centre_gff_m);

}  // namespace telltale::geometry
