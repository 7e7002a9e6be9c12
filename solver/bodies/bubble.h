// SPDX-License-Identifier: GPL-3.0-or-later
// A closed separation bubble by source outflow (docs/theory.md §3: "source outflow for
// ... laminar bubbles (lee of mast): net-zero source/sink for a closed bubble; constant
// static pressure over most of the bubble"; Wilkinson 1989). Over the bubble's panels the
// normal velocity V_N is not zero but found so that the pressure is as nearly the same on
// every bubble panel as a smooth outflow allows, with the bubble neither gaining nor
// losing fluid: sum V_N dS = 0 exactly. The bubble pressure is an unknown too.
//
// V_N is a sum of smooth modes, Legendre P_i(u) P_j(v) in two surface coordinates of the
// bubble (u across, v along, each in [-1, 1]). Panel-by-panel unknowns do not work: the
// surface velocity (central differences of mu) does not see a checkerboard of V_N, and
// an exactly constant pressure up to the bubble's edges needs singular outflow there;
// the recovery zone that would resolve it is not modelled yet. So the condition is met in
// the least-squares sense: minimise sum dS (|V|^2 - q_b^2)^2 over the modes and q_b,
// subject to sum V_N dS = 0 (Gauss-Newton with the constraint by a Lagrange multiplier).
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "bodies/body_solver.h"

namespace telltale::bodies {

struct BubbleSpec {
  int body = 0;                              ///< which body of the solver
  std::vector<int> panels;                   ///< the bubble's panels on that body
  std::vector<Eigen::Vector2d> coordinates;  ///< (u, v) in [-1, 1]^2 per bubble panel
  int modes_u = 9;                           ///< Legendre degrees 0..modes_u-1 across
  int modes_v = 3;                           ///< and 0..modes_v-1 along
  /// The closure (recovery) zone |u| < recovery_u: outflow, but no pressure condition
  /// (docs/theory.md §3: "rapid recovery at its end"). The two sides of a mast's bubble
  /// close on the rear line, u = 0.
  double recovery_u = 0.3;
  /// sum V_N dS = 0 (a closed bubble). false: an open base (the hull's transom,
  /// bodies/base_flow.h), whose fluid leaves with the wake; then the pressure must be set.
  bool net_zero = true;
  /// V_N >= 0 on every panel (an open base can only blow out; docs/bodies.md "The hull's
  /// base flow"): each Gauss-Newton step is then a bounded least squares (active set).
  bool outflow_only = false;
  /// Each mode times (1 - u^2)^edge_exponent: > 0 makes V_N vanish on the lines u = +-1
  /// (0.5: V_N ~ s^1/2 from the line, the free streamline leaving the body tangentially;
  /// docs/bodies.md "An open wake behind the mast"); 0: the modes as they are (V_N jumps
  /// at the lines, a source sheet's edge: a logarithmic singularity of the wall speed).
  double edge_exponent = 0.0;
  /// > 0: the bubble's speed q_b set (its Cp 1 - q_b^2/U^2), not an unknown.
  double set_speed_mps = 0.0;
  int max_iterations = 200;
  double tolerance = 1e-8;  ///< on the relative decrease of the objective (Gauss-Newton on a
                            ///< non-zero residual converges linearly)
  void validate(Validator& v, const BodySolver& solver) const;
};

struct BubbleSolution {
  enum class Termination { kConverged, kIterationLimit };
  BodySolution flow;                ///< the flow with the outflow applied
  std::vector<double> outflow_mps;  ///< V_N on each bubble panel (spec order)
  double cp_bubble = 0.0;           ///< the bubble's Cp, 1 - q_b^2 / U^2
  double cp_rms_deviation = 0.0;    ///< area-weighted RMS of Cp - cp_bubble, |u| >= recovery_u
  int iterations = 0;
  Termination termination = Termination::kIterationLimit;
  std::string message;
};

/// The tangential surface velocity is linear in V_N, so one solve per mode gives its
/// sensitivities and the Gauss-Newton steps need no further solve; one last solve gives
/// the flow. Throws ValidationError on a bad spec.
BubbleSolution solve_with_bubble(const BodySolver& solver, const Vec3& onset_gff_mps, const BubbleSpec& spec);

/// The bubble inside a larger flow (docs/bodies.md "Bubble"): the mast beside the sails,
/// where the mast's surface velocity comes from the whole system each step. The modes'
/// sensitivities are those of the body alone (`solver`, uniform onset): the sails' response
/// to the mast's outflow is left out of them, so each step's update is a Gauss-Newton step
/// of the linearised model t(c') = t_now + G (c' - c) about the run's own velocities, and
/// the run's fixed point (if it reaches one) has the bubble's pressure condition met with
/// the whole system's velocities, sum V_N dS = 0 at every step.
class CoupledBubble {
 public:
  /// One solve per mode on `solver` (the body alone) for the sensitivities G; the start
  /// as solve_with_bubble's. Throws ValidationError on a bad spec.
  CoupledBubble(const BodySolver& solver, const Vec3& onset_gff_mps, const BubbleSpec& spec);
  /// From the run's tangential surface velocity on the bubble's panels (spec order, the
  /// V_N n part removed), Gauss-Newton on the linearised model to its minimum (at most
  /// max_iterations), the change of the modes under-relaxed by `relaxation`. Returns the
  /// new V_N per bubble panel (spec order).
  const std::vector<double>& update(const std::vector<Vec3>& tangential_gff_mps, double relaxation = 1.0);
  /// A set bubble pressure instead of the least-squares one: the condition becomes
  /// |V_k|^2 - w_k = q_b^2 with q_b given. w_k = |V_A(z_k)|^2 - |V_A(z_ref)|^2 makes it the
  /// constant static pressure of a run in a wind gradient (its total-head Cp constant), q_b
  /// then being the bubble's speed at z_ref; e.g. q_b from the wall flow at the separation
  /// line (the free-streamline bubble's pressure is the separation point's).
  void set_condition(const std::vector<double>& offset_m2ps2, double bubble_speed_mps);
  /// The modes and q_b of `from` (the same modes on lines moved: the outflow keeps its
  /// shape in (u, v)), projected onto sum V_N dS = 0 over this bubble's panels; nothing if
  /// the mode counts differ.
  void carry_modes(const CoupledBubble& from);
  const std::vector<double>& outflow_mps() const { return outflow_; }
  double bubble_speed_mps() const;  ///< q_b of the last update
  const BubbleSpec& spec() const { return spec_; }

 private:
  struct Model;
  std::shared_ptr<Model> model_;
  BubbleSpec spec_;
  std::vector<double> outflow_;
};

/// The lee side of a vertical mast from a separation angle (from the upstream
/// stagnation line, about the onset) round the back, below z_top: side panels only;
/// u = the angle across the bubble, v = the height, both mapped to [-1, 1].
BubbleSpec mast_lee_bubble(const BodySolver& solver, int body, const Vec3& onset_gff_mps,
                           const Vec3& axis_point_gff_m, double separation_rad, double z_top_m);
/// The same with a separation angle of its own on each side: [0] where the outward normal
/// points to port of the onset (theta < 0), [1] to starboard.
BubbleSpec mast_lee_bubble(const BodySolver& solver, int body, const Vec3& onset_gff_mps,
                           const Vec3& axis_point_gff_m, const std::array<double, 2>& separation_rad,
                           double z_top_m);

}  // namespace telltale::bodies
