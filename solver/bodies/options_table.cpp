// SPDX-License-Identifier: GPL-3.0-or-later
// The one place where the limits of the mast and hull fields are written
// (docs/project-format.md `mast` and `hull` are checked against these tables by tests/io).
#include "bodies/options_table.h"

namespace telltale::bodies {

const opt::EnumNames<MastSection> kMastSectionNames{{MastSection::kCircular, "circular"},
                                                    {MastSection::kElliptical, "elliptical"},
                                                    {MastSection::kWingMast, "wing"}};
const opt::EnumNames<SeparationCriterion> kSeparationCriterionNames{
    {SeparationCriterion::kAngle, "angle"},
    {SeparationCriterion::kStratford, "stratford"},
    {SeparationCriterion::kBoundaryLayer, "boundary_layer"}};
const opt::EnumNames<BasePressure> kBasePressureNames{{BasePressure::kEdge, "edge"},
                                                      {BasePressure::kSet, "set"}};
const opt::EnumNames<BubblePressure> kBubblePressureNames{{BubblePressure::kSeparationLine, "lines"},
                                                          {BubblePressure::kSet, "set"}};

namespace {

#define TT_REF(member)   \
  [](auto& o) -> auto& { \
    return o.member;     \
  }

opt::Table<MastSpec> make_mast() {
  using M = MastSpec;
  return {
      opt::enumeration<M>("section", "Section", kMastSectionNames,
                          "circular, elliptical or NACA 00xx wing-mast section", TT_REF(section)),
      opt::scalar<M>("chord_m", "Chord", "m", 1e-3, 10.0, "fore-and-aft length of the section",
                     TT_REF(chord_m)),
      opt::scalar<M>("thickness_m", "Thickness", "m", 1e-3, 10.0,
                     "athwartships width (not used by a circular section)", TT_REF(thickness_m)),
      opt::scalar<M>("rotation_rad", "Rotation", "rad", -3.14159, 3.14159,
                     "chord direction from +X, positive toward +Y", TT_REF(rotation_rad)),
      opt::vec3<M>("foot_gff_m", "Foot", "m", -1e3, 1e3,
                   "centre of the base section (z = 0: on the water, open on the mirror)",
                   TT_REF(foot_gff_m)),
      opt::scalar<M>("height_m", "Height", "m", 1e-3, 200.0, "base to masthead", TT_REF(height_m)),
      opt::scalar<M>("n_around", "Panels round", "", 4, 2000, "panels round the section", TT_REF(n_around)),
      opt::scalar<M>("n_height", "Panels up", "", 1, 2000, "panels base to masthead", TT_REF(n_height)),
      opt::scalar<M>("n_cap", "Cap rings", "", 1, 2000, "rings on each closing cap", TT_REF(n_cap)),
      // The lee bubble (docs/bodies.md "The mast's lee bubble in a run").
      opt::scalar<M>("bubble", "Lee bubble", "", 0, 1,
                     "the lee-side bubble in the run: constant pressure, net-zero source outflow",
                     TT_REF(bubble.enabled)),
      opt::enumeration<M>("bubble_separation", "Separation from", kSeparationCriterionNames,
                          "angle: bubble_separation_deg from the stagnation line; stratford: Stratford's "
                          "laminar criterion on the run's surface speed; boundary_layer: the integral "
                          "boundary layer marched on it from the stagnation line",
                          TT_REF(bubble.criterion)),
      opt::scalar<M>("bubble_separation_fixed_point", "Lines on the bubble's flow", "", 0, 1,
                     "boundary_layer: the layer marched again each step on the bubble's own flow, the "
                     "lines moved to their fixed point",
                     TT_REF(bubble.line_fixed_point)),
      opt::scalar<M>("bubble_open_wake", "Open wake behind the mast", "", 0, 1,
                     "the lee side an open wake (net source outflow at the separation lines' pressure, "
                     "no closure on the mast) instead of the closed bubble",
                     TT_REF(bubble.open_wake)),
      opt::enumeration<M>("bubble_pressure", "Lee pressure from", kBubblePressureNames,
                          "lines: the flow's next to the separation lines (the open wake's: their speed); "
                          "set: bubble_cp, e.g. a measured base pressure",
                          TT_REF(bubble.pressure)),
      opt::scalar<M>("bubble_cp", "Lee Cp", "", -3.0, 0.99,
                     "the lee region's Cp with bubble_pressure set, against the apparent wind at the "
                     "mast's mid-height (a circular cylinder's measured subcritical base: -1.0 to -1.2)",
                     TT_REF(bubble.cp)),
      opt::scalar<M>("bubble_separation_deg", "Separation angle", "deg", 30.0, 170.0,
                     "from the stagnation line round each side (angle criterion)",
                     TT_REF(bubble.separation_deg)),
      opt::scalar<M>("bubble_top_gap_m", "Bubble top gap", "m", 0.0, 200.0,
                     "the bubble ends this far below the masthead", TT_REF(bubble.top_gap_m)),
      opt::scalar<M>("bubble_from_step", "Bubble lines at step", "", 1, 1000000,
                     "the step whose flow gives the stagnation and separation lines; outflow from the next",
                     TT_REF(bubble.from_step)),
      opt::scalar<M>("bubble_modes_across", "Bubble modes across", "", 1, 20,
                     "Legendre degrees of the outflow across the bubble", TT_REF(bubble.modes_across)),
      opt::scalar<M>("bubble_modes_along", "Bubble modes up", "", 1, 20,
                     "Legendre degrees of the outflow up the mast", TT_REF(bubble.modes_along)),
      opt::scalar<M>("bubble_relaxation", "Bubble relaxation", "", 1e-3, 1.0,
                     "fraction of each step's change of the outflow applied", TT_REF(bubble.relaxation)),
  };
}

opt::Table<HullSpec> make_hull() {
  using H = HullSpec;
  return {
      opt::scalar<H>("length_m", "Length", "m", 0.1, 200.0, "stem head to transom at the sheer",
                     TT_REF(length_m)),
      opt::scalar<H>("beam_m", "Beam", "m", 0.05, 50.0, "largest beam at the sheer", TT_REF(beam_m)),
      opt::scalar<H>("freeboard_m", "Freeboard", "m", 0.01, 20.0, "at the lowest point of the sheer",
                     TT_REF(freeboard_m)),
      opt::scalar<H>("sheer_bow_m", "Sheer at the bow", "m", 0.0, 20.0, "rise of the sheer at the stem",
                     TT_REF(sheer_bow_m)),
      opt::scalar<H>("sheer_stern_m", "Sheer at the stern", "m", 0.0, 20.0,
                     "rise of the sheer at the transom", TT_REF(sheer_stern_m)),
      opt::scalar<H>("lowest_sheer_fraction", "Lowest sheer at", "", 0.05, 0.95,
                     "where the sheer is lowest, fraction of the length from the stem",
                     TT_REF(lowest_sheer_fraction)),
      opt::scalar<H>("max_beam_fraction", "Largest beam at", "", 0.05, 0.95,
                     "where the beam is largest, fraction of the length", TT_REF(max_beam_fraction)),
      opt::scalar<H>("entry_exponent", "Entry exponent", "", 1.0, 10.0,
                     "half-breadth 1 - (1 - x/x_max)^k forward: 1 a wedge, 2 parabolic",
                     TT_REF(entry_exponent)),
      opt::scalar<H>("transom_beam_fraction", "Transom beam", "", 0.0, 1.0,
                     "transom beam / beam (0: a canoe stern)", TT_REF(transom_beam_fraction)),
      opt::scalar<H>("stem_rake_m", "Stem rake", "m", 0.0, 60.0,
                     "the stem at the waterline lies this far aft of the stem head", TT_REF(stem_rake_m)),
      opt::scalar<H>("transom_rake_m", "Transom rake", "m", -20.0, 20.0,
                     "the transom's top lies this far aft of its foot", TT_REF(transom_rake_m)),
      opt::scalar<H>("flare", "Flare", "", 0.0, 0.9,
                     "waterline half-breadth = (1 - flare) x sheer half-breadth", TT_REF(flare)),
      opt::vec3<H>("stem_head_gff_m", "Stem head", "m", -1e3, 1e3, "x and y of the stem (z is ignored)",
                   TT_REF(stem_head_gff_m)),
      opt::scalar<H>("n_length", "Stations", "", 2, 2000,
                     "stations - 1, full cosine (fine at stem and transom)", TT_REF(n_length)),
      opt::scalar<H>("n_side", "Panels up a side", "", 1, 2000, "panels up each topside", TT_REF(n_side)),
      opt::scalar<H>("n_deck", "Panels across the deck", "", 1, 2000, "panels across the deck",
                     TT_REF(n_deck)),
      // The transom's base flow (docs/bodies.md "The hull's base flow").
      opt::scalar<H>("base_flow", "Base flow", "", 0, 1,
                     "the transom's separated base flow in the run: constant pressure by source outflow",
                     TT_REF(base_flow.enabled)),
      opt::enumeration<H>("base_flow_pressure", "Base pressure from", kBasePressureNames,
                          "edge: the wall flow's just upstream of the transom's edge; set: base_flow_cp",
                          TT_REF(base_flow.pressure)),
      opt::scalar<H>("base_flow_cp", "Base Cp", "", -3.0, 1.0, "the base Cp with base_flow_pressure set",
                     TT_REF(base_flow.cp)),
      opt::scalar<H>(
          "base_flow_edge_band", "Edge band", "", 0.05, 2.0,
          "edge: the wall flow over the panels within this fraction of the transom's height of its edge",
          TT_REF(base_flow.edge_band)),
      opt::scalar<H>("base_flow_modes", "Base flow modes", "", 1, 10,
                     "Legendre degrees of the outflow across and up the transom", TT_REF(base_flow.modes)),
      opt::scalar<H>("base_flow_from_step", "Base flow from step", "", 1, 1000000,
                     "the outflow from the step after this one", TT_REF(base_flow.from_step)),
      opt::scalar<H>("base_flow_relaxation", "Base flow relaxation", "", 1e-3, 1.0,
                     "fraction of each step's change of the outflow applied", TT_REF(base_flow.relaxation)),
      opt::scalar<H>("base_flow_outflow_only", "Base flow outflow only", "", 0, 1,
                     "V_N >= 0 on every transom panel: the base only blows out (bounded least squares)",
                     TT_REF(base_flow.outflow_only)),
      opt::scalar<H>("base_flow_lee_topside", "Base flow on the lee topside", "", 0, 1,
                     "the lee topside's aft run separated too, from the boundary layer marched along "
                     "its rows; the base flow over it",
                     TT_REF(base_flow.lee_topside)),
  };
}

}  // namespace

const opt::Table<MastSpec>& mast_table() {
  static const opt::Table<MastSpec> t = make_mast();
  return t;
}

const opt::Table<HullSpec>& hull_table() {
  static const opt::Table<HullSpec> t = make_hull();
  return t;
}

}  // namespace telltale::bodies
