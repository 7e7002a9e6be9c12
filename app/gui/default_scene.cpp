// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/default_scene.h"

#include "geometry/mesh.h"
#include "geometry/sail.h"

namespace telltale::app {

viz::SceneContent test2_mould_scene() {
  const geometry::SailPlan plan = geometry::paper_test2_sail();
  const geometry::MouldSurface mould(plan);
  viz::SurfaceLayer sail;
  sail.label = plan.name;
  sail.grid = geometry::mesh(mould, 30, 10);  // the paper's Test 2 aero grid
  sail.scalar.title = "Camber depth [m]";
  sail.scalar.location = viz::ScalarLocation::kNode;
  sail.scalar.values = viz::camber_depth_m(sail.grid);
  viz::SceneContent scene;
  scene.sails.push_back(std::move(sail));
  scene.colour_map = viz::ColourMap::kViridis;  // a magnitude: sequential map
  return scene;
}

}  // namespace telltale::app
