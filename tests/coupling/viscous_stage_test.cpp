// SPDX-License-Identifier: GPL-3.0-or-later
// The viscous stage (coupling/detail/stage.h, make_viscous_stage) on the paper's Test 2 sail
// (docs/validation.md A3, resources/examples/test2-trapezoid.json): after the aero stage
// it gives every panel of both faces a finite layer.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "coupling/detail/stage.h"
#include "io/project.h"

namespace telltale::coupling {
namespace {

TEST(ViscousStage, Test2SailEveryPanelBothFacesFinite) {
  RunState run;
  run.c = io::load_project(std::filesystem::path(TELLTALE_SOURCE_DIR) / "resources" / "examples" /
                           "test2-trapezoid.json")
              .project.analysis;
  run.build_sails();
  const auto aero_stage = make_aero_stage(run);
  boundary_layer::SailOptions o;
  o.enabled = true;
  const auto viscous = make_viscous_stage(o);
  StepRecord record;
  std::optional<aero::StepResult> result;
  StepContext ctx{run, record, result};
  for (int k = 0; k < 5; ++k) {  // a few aero steps: the wake is shed, the faces settle
    aero_stage->step(ctx);
    viscous->step(ctx);
  }
  ASSERT_EQ(run.layers.size(), run.sails.size());
  const boundary_layer::SailBoundaryLayer& l = run.layers.front();
  EXPECT_EQ(l.panels_i * l.panels_j,
            static_cast<int>(surface_of(*result, run.sails.front()).panel_area_m2.size()));
  EXPECT_EQ(l.degraded_lines, 0);
  for (const boundary_layer::FacePanels* f : {&l.windward, &l.leeward}) {
    for (std::size_t p = 0; p < f->cf.size(); ++p) {
      for (double v : {f->cf[p], f->delta_star_m[p], f->theta_m[p], f->h[p]})
        ASSERT_TRUE(std::isfinite(v)) << p;
      EXPECT_GT(f->theta_m[p], 0.0) << p;
    }
  }
}

}  // namespace
}  // namespace telltale::coupling
