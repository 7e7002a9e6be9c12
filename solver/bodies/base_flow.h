// SPDX-License-Identifier: GPL-3.0-or-later
// The hull's separated base flow by source outflow (docs/bodies.md "The hull's base flow";
// docs/theory.md §3: "source outflow for bluff bases (lee of hull)"; the paper's "Flow
// Separation Model", its Figure 3: the source model "fills" the base with fluid at about
// the onset speed). The transom separates at its sharp edges with the topsides and the
// deck, so the separation line is the edge itself; over the transom's panels V_N is a sum
// of smooth modes (bodies::CoupledBubble with net_zero false: the base's fluid leaves with
// the wake) found so that the pressure there is constant, at the wall flow's just upstream
// of the edge (free-streamline: the base pressure is the separation point's) or at a set Cp.
#pragma once
#include <string>
#include <vector>

#include "bodies/bubble.h"
#include "bodies/separation.h"

namespace telltale::bodies {

/// The transom's panels: those facing aft, the outward normal within 25 deg of the hull's
/// +X (the hull runs along +X from the stem: bodies/hull.h). A canoe stern's topsides end
/// further from +X than that (tests/bodies/base_flow_test.cpp: none found), so it has none.
std::vector<int> transom_panels(const std::vector<Panel>& panels);

/// The upstream side of the region's separation edge: the panels outside `region` whose
/// centroid lies within `fraction` x the region's height of one of its corners. A band of
/// set width, not the panels next to the edge: with a jump of V_N from 0 to about U at the
/// edge the wall speed has a logarithmic singularity there (a source sheet's edge), so the
/// panels next to it, narrower with every refinement (full-cosine stations), give a base
/// pressure that does not converge; over a band the singularity is integrable.
std::vector<int> edge_band(const BodyMesh& mesh, const std::vector<Panel>& panels,
                           const std::vector<int>& region, double fraction);

/// The base's outflow spec on `region` of body `body`: u across (y), v up (z), each mapped
/// to [-1, 1], modes x modes Legendre modes, the pressure condition on every panel (the
/// recovery is downstream, in the wake), not net-zero, the speed q_b set.
BubbleSpec base_flow_spec(const BodySolver& solver, int body, const std::vector<int>& region, int modes,
                          double speed_mps, bool outflow_only = false);

struct BaseFlowSolution {
  BodySolution flow;                ///< the flow with the outflow applied
  std::vector<int> panels;          ///< the transom's
  std::vector<int> edge;            ///< the separation edge's upstream band (edge_band)
  std::vector<double> outflow_mps;  ///< V_N on `panels`
  double cp_base = 0.0;             ///< the base Cp held (1 - q_b^2 / U^2)
  double cp_edge = 0.0;             ///< 1 - (area-weighted mean |V|^2 over `edge`) / U^2 in `flow`
  double cp_rms_deviation = 0.0;    ///< area-weighted RMS of Cp - cp_base over the transom
  double net_outflow_m3ps = 0.0;    ///< sum V_N dS
  int iterations = 0;               ///< of the edge pressure's fixed point (kEdge)
  bool converged = false;           ///< |change of q_b| <= 1e-8 U (kEdge), or the set Cp
};

/// Body `body` of `solver` alone in a uniform onset with its transom's base flow: with
/// kEdge q_b is the edge band's mean speed, found by the secant method (at most 100 solves).
/// Throws ValidationError if the body has no transom or the options are out of range.
BaseFlowSolution solve_with_base_flow(const BodySolver& solver, int body, const Vec3& onset_gff_mps,
                                      const BaseFlowOptions& options);

}  // namespace telltale::bodies
