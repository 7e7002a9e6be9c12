// SPDX-License-Identifier: GPL-3.0-or-later
// The viscous stage (coupling/detail/stage.h): after the aero stage, the boundary layer on both
// faces of every sail from this step's face velocities (docs/theory.md §4). A skeleton:
// it fills RunState::layers (per panel Cf, delta*, theta, H, state per face) and feeds
// nothing back yet; the friction loads and the displacement source are the next step.
#include "boundary_layer/sail_faces.h"
#include "coupling/detail/stage.h"

namespace telltale::coupling {
namespace {

class ViscousStage final : public Stage {
 public:
  explicit ViscousStage(const boundary_layer::Options& o) : options_(o) {
    options_.validate().throw_if_any();
  }
  void step(StepContext& ctx) override {
    if (!ctx.aero) return;  // structure-only: no face velocities
    ctx.run.layers.clear();
    for (const SailModel& sail : ctx.run.sails) {
      const aero::SurfaceSnapshot& s = surface_of(*ctx.aero, sail);
      ctx.run.layers.push_back(boundary_layer::march_sail_faces(s.panels_i, s.panels_j, s.panel_centre_gff_m,
                                                                s.windward_velocity_gff_mps,
                                                                s.leeward_velocity_gff_mps, options_));
    }
  }

 private:
  boundary_layer::Options options_;
};

}  // namespace

std::unique_ptr<Stage> make_viscous_stage(const boundary_layer::Options& options) {
  return std::make_unique<ViscousStage>(options);
}

}  // namespace telltale::coupling
