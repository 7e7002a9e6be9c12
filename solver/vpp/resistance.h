// SPDX-License-Identifier: GPL-3.0-or-later
// Total hydrodynamic resistance of the boat (canoe body + keel + rudder) at a speed, a
// heel and a heeling force: the sum of the DSYHS terms (docs/vpp.md §2).
#pragma once
#include "vpp/boat.h"
#include "vpp/dsyhs.h"
#include "vpp/water.h"

namespace telltale::vpp {

/// Every term in N, positive = resisting.
struct ResistanceBreakdown {
  double friction_hull_N = 0.0;        ///< ITTC-57 on Sc, Re on 0.7 Lwl
  double friction_keel_N = 0.0;        ///< ITTC-57 on the keel, Re on its mean chord, form factor
  double friction_rudder_N = 0.0;      ///< same for the rudder
  double residuary_hull_N = 0.0;       ///< Keuning & Katgert 2008
  double residuary_hull_heel_N = 0.0;  ///< Keuning & Sonnenberg heel delta
  double viscous_heel_N = 0.0;         ///< Larsson & Eliasson heel delta
  double residuary_keel_N = 0.0;
  double residuary_keel_heel_N = 0.0;
  double induced_N = 0.0;  ///< from the heeling force through the effective draught
  double total_N() const {
    return friction_hull_N + friction_keel_N + friction_rudder_N + residuary_hull_N + residuary_hull_heel_N +
           viscous_heel_N + residuary_keel_N + residuary_keel_heel_N + induced_N;
  }
};

class Resistance {
 public:
  explicit Resistance(Boat boat, Water water = {});
  /// speed_mps > 0 with Fn <= 0.75 (the DSYHS 2008 range); throws std::out_of_range beyond.
  ResistanceBreakdown at(double speed_mps, double heel_rad, double heeling_force_N) const;
  double froude(double speed_mps) const;
  double max_speed_mps() const;  ///< Fn 0.75
  const Boat& boat() const { return boat_; }
  const Water& water() const { return water_; }

 private:
  double foil_friction_N(const Foil& foil, double speed_mps) const;
  Boat boat_;
  Water water_;
  HullResiduary residuary_;
  double sc_m2_ = 0.0;
};

/// Hoerner's form factor of a foil section of thickness ratio t/c: 1 + 2 t/c + 60 (t/c)^4.
double foil_form_factor(double thickness_ratio);

}  // namespace telltale::vpp
