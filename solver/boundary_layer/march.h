// SPDX-License-Identifier: GPL-3.0-or-later
// The 2-D integral boundary layer along one surface streamline with a prescribed edge
// velocity U_e(s) (docs/theory.md §4): laminar start at a sharp edge or a stagnation
// point, e^N or Michel transition (or a trip), lagged turbulent layer, laminar bubbles
// (transition in the separated shear layer, turbulent reattachment or burst), and an
// inverse mode that carries the march through separation.
#pragma once
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "boundary_layer/options.h"

namespace telltale::boundary_layer {

enum class FlowState {
  kLaminar,    ///< attached laminar
  kBubble,     ///< inside a laminar separation bubble (separated, laminar or turbulent)
  kTurbulent,  ///< attached turbulent
  kSeparated,  ///< turbulent separation, or a bubble that never reattached (burst)
};
const char* to_string(FlowState s);

/// The layer at one input station.
struct Station {
  double s_m;
  double ue_mps;     ///< prescribed edge velocity
  double ue_bl_mps;  ///< edge velocity of the solution (differs from ue_mps in inverse mode)
  double theta_m;
  double delta_star_m;
  double h;
  double cf;  ///< on ue_bl; at s[0] the first interior station's value (singular there)
  double re_theta;
  double n_amp;      ///< amplification exponent (laminar; frozen after transition)
  double sqrt_ctau;  ///< turbulent shear stress^(1/2); 0 while laminar
  FlowState state;
  bool inverse;  ///< solved in inverse mode (prescribed H)
};

enum class Termination {
  kCompleted,  ///< every interval solved
  kDegraded,   ///< some sub-steps had no converged solution and carried the layer over
};

struct Result {
  std::vector<Station> stations;
  std::optional<double> transition_s_m;
  bool transition_forced = false;
  std::optional<double> laminar_separation_s_m;  ///< first Cf = 0 (or singular point) while laminar
  std::optional<double> reattachment_s_m;        ///< turbulent reattachment of a bubble
  std::optional<double> turbulent_separation_s_m;
  bool bubble_burst = false;  ///< a laminar separation that never reattached
  Termination termination = Termination::kCompleted;
  int unconverged_substeps = 0;
  std::string message;
};

/// Marches the layer along s_m (strictly increasing, s_m[0] the sharp edge or the
/// stagnation point) with edge velocity ue_mps (>= 0; ue_mps[0] == 0 marks a
/// stagnation point). Throws ValidationError for invalid options or input.
Result march(std::span<const double> s_m, std::span<const double> ue_mps, const Options& options = {});

/// Squire-Young drag coefficient of one surface from its trailing-edge layer:
/// Cd = 2 theta / c (ue_TE / U_inf)^((H_TE + 5) / 2).
double squire_young_cd(double theta_te_m, double h_te, double ue_te_over_uinf, double chord_m);

}  // namespace telltale::boundary_layer
