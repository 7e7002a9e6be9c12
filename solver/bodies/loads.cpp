// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodies/loads.h"

#include <Eigen/Geometry>

namespace telltale::bodies {

PressureLoads pressure_loads(const std::vector<Panel>& panels, const std::vector<double>& cp, double q_Pa) {
  PressureLoads L;
  L.panel_force_N.reserve(panels.size());
  for (size_t k = 0; k < panels.size(); ++k) {
    const Vec3 f = -q_Pa * cp[k] * panels[k].area_m2 * panels[k].normal;
    L.panel_force_N.push_back(f);
    L.force_N += f;
    L.moment_Nm += panels[k].centroid_gff_m.cross(f);
  }
  return L;
}

}  // namespace telltale::bodies
