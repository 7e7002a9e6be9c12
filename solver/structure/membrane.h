// SPDX-License-Identifier: GPL-3.0-or-later
// The sail structural model of Maskew & DeBord 2009 ("STRUCTURAL ANALYSIS", docs/theory.md §5):
// a network of straight, tension-only cords between the nodes of a structures grid laid on
// the sail's mould surface, loaded by node pressures, solved to equilibrium by damped Newton.
//
// Grid convention (core/types.h): ni x nj nodes, i chordwise (u, luff -> leech), j spanwise
// (v, foot -> head), GFF metres. The +normal of the grid is dP/di x dP/dj, which points to
// windward; a positive node pressure pushes the node along +normal.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/cancel.h"
#include "core/constants.h"
#include "core/grid_parameters.h"
#include "core/types.h"
#include "core/validation.h"

namespace telltale::structure {

using Vec2 = Eigen::Vector2d;

/// Cord families of one structures cell (paper Figure 5).
enum class CordKind {
  kU,              ///< along i (chordwise), on cell edges
  kV,              ///< along j (spanwise), on cell edges
  kDiagonalPlus,   ///< (i, j) -> (i+1, j+1)
  kDiagonalMinus,  ///< (i+1, j) -> (i, j+1)
};

enum class SailEdge { kLuff, kLeech, kFoot, kHead };  ///< i = 0, i = ni-1, j = 0, j = nj-1

/// Base film or cloth. Strengths are A*E per metre of material width [N/m] along the
/// material directions mapped to the cords; each cord receives strength x its tributary
/// width (a cell's area over the cord length, shared by the cells beside an edge cord).
struct BaseMaterial {
  double strength_u_N_per_m = 0.0;         ///< e.g. Mylar emd, or woven fill (cross-cut)
  double strength_v_N_per_m = 0.0;         ///< e.g. Mylar etd, or woven warp
  double strength_diagonal_N_per_m = 0.0;  ///< e.g. Mylar eshear, or woven bias (both diagonals)

  /// Film of given moduli [Pa] and thickness [m], `layers` plies; md along u if md_along_u.
  static BaseMaterial film(double modulus_md_Pa, double modulus_td_Pa, double modulus_bias_Pa,
                           double thickness_m, int layers = 1, bool md_along_u = true);
  /// Isotropic film as a cord lattice: for square cells the u, v and diagonal cords of
  /// strength 0.75 E t each reproduce the plane-stress stiffness with nu = 1/3 (derivation
  /// in material.cpp). Example: 1 mil Mylar (E ~ 4.8 GPa) -> 91 kN/m per layer.
  static BaseMaterial isotropic_film(double modulus_Pa, double thickness_m, int layers = 1);
  /// Woven cloth given as fill / warp / bias strengths [N/m].
  static BaseMaterial woven(double fill_N_per_m, double warp_N_per_m, double bias_N_per_m,
                            bool fill_along_u = true);
};

/// One fibre ("string") laid on the sail: a polyline either in mould parameters (u, v) in
/// [0,1]^2 or in 3-D GFF points on the mould (projected onto it). Its strength A*E [N] is given
/// to the nearest cords of every cell it crosses (fibre_mapping.h).
struct Fibre {
  std::vector<Vec2> points_uv;     ///< used if not empty
  std::vector<Vec3> points_gff_m;  ///< used if points_uv is empty
  double strength_N = 0.0;         ///< A * E of the fibre [N]

  /// A*E [N] of a fibre of `denier` (g per 9000 m), Young's modulus [GPa], density [kg/m^3].
  static double strength_from_denier(double denier, double modulus_GPa, double density_kg_m3);
};

/// Extra A*E [N] on every cord of one edge (luff rope, leech / foot tapes).
struct EdgeReinforcement {
  SailEdge edge = SailEdge::kLeech;
  double strength_N = 0.0;
};

struct NodeIndex {
  int i = 0;
  int j = 0;
};

/// A fixed node moved by a prescribed displacement from the mould (the paper's "bent mast").
struct PrescribedDisplacement {
  NodeIndex node;
  Vec3 displacement_gff_m = Vec3::Zero();
};

/// A node held by a linear spring to an anchor point (a clew on its sheet).
struct SpringSupport {
  NodeIndex node;
  double stiffness_N_per_m = 0.0;
  bool anchor_at_mould = true;       ///< anchor = the node's mould position
  Vec3 anchor_gff_m = Vec3::Zero();  ///< used if !anchor_at_mould
};

/// Boundary conditions. A loose foot = fix the luff (and tack), leave the foot free and hold
/// the clew by a fixed node or a SpringSupport.
struct Constraints {
  std::vector<SailEdge> fixed_edges;               ///< mast / forestay / boom lines
  std::vector<NodeIndex> fixed_nodes;              ///< corners and other points
  std::vector<PrescribedDisplacement> prescribed;  ///< fixed and displaced ("bent mast")
  std::vector<SpringSupport> springs;
};

/// A batten along grid row j (nodes i_first..i_last): a beam of bending stiffness EI with an
/// axial end (compression) load, acting on the nodes of its row.
struct Batten {
  int row_j = 0;
  double bending_stiffness_Nm2 = 0.0;  ///< EI
  double end_load_N = 0.0;             ///< compression pushing the pocket ends apart
  int i_first = 0;
  int i_last = -1;  ///< -1: to the leech (ni-1)
};

struct MembraneSpec {
  BaseMaterial material;
  double poisson_ratio = 0.3;  ///< PR of paper eq. 10 (0.3-0.4), < 0.5
  std::vector<Fibre> fibres;
  std::vector<EdgeReinforcement> edge_reinforcements;
  Constraints constraints;
  std::vector<Batten> battens;
  double areal_mass_kg_m2 = 0.0;  ///< membrane weight term (on the mould area)
  Vec3 gravity_gff_ms2{0.0, 0.0, -constants::kGravity_ms2};
  /// Amplitude of the initial normal displacement [m] (paper: "a small normal displacement is
  /// applied to establish an initial strain"). Shape: the small-deflection shape of a uniformly
  /// tensioned membrane (discrete Poisson problem, zero on supported nodes); its sign follows
  /// the net normal load of the first solve. 0 = start exactly from the mould.
  double initial_normal_displacement_m = 0.01;
  /// Scale that shape (one-mode Ritz balance of load and cord work, amplitude >= the value
  /// above) before the first Newton update: a good start for large deflections (validation A2).
  bool fit_initial_amplitude = true;
  /// Mould parameters of the grid columns / rows (size ni / nj, increasing from 0 to 1).
  /// Empty u or v: equally spaced. structures_grid.h fills them.
  GridParameters grid;

  /// `grid` on `mould`, an empty u or v replaced by equal spacing.
  GridParameters grid_on(const StructuredGrid& mould) const;
  /// All problems with this spec on `mould` (field, value, limit), empty if fine.
  Validator validate(const StructuredGrid& mould) const;
};

/// Node loads, one entry per grid node (index j*ni + i). Empty vectors mean zero.
struct NodeLoads {
  std::vector<double> pressure_Pa;             ///< along the CURRENT +normal (windward)
  std::vector<Vec3> friction_traction_gff_Pa;  ///< tangential traction, on the current area

  static NodeLoads uniform(const StructuredGrid& grid, double pressure_Pa);
};

/// The area each node's loads act on [m2] (index j*ni + i): a quarter of the area of every
/// cell around the node, on the positions `x_gff_m` of `grid`'s nodes (docs/theory.md §5,
/// Figure 7). NodeLoads' pressure and friction traction load a node over this area; a
/// force per node is a traction of force / area.
std::vector<double> node_area_m2(const StructuredGrid& grid, const std::vector<Vec3>& x_gff_m);

/// How one equilibrium solve (solve_equilibrium) or one Newton update (relax_step) ended.
/// Not a run termination (core/run.h Termination): it says why the Newton iteration
/// stopped; a run that relaxes a membrane step by step reads it per update (coupling
/// ends with kStructureFailed unless the update was applied: kConverged or kMaxIterations).
enum class SolveStatus {
  kConverged,
  kMaxIterations,     ///< budget exhausted, residual still above tolerance
  kStrengthExceeded,  ///< no equilibrium: cords pass the eq. 10 peak AE/(4 PR) at 1/(2 PR)
  kMechanism,         ///< singular tangent / unbounded update: a node or region is unsupported
  kDiverged,          ///< residual grew without bound or line search failed repeatedly
  kNonFinite,         ///< NaN/Inf met (loads or state); state restored to the last finite one
  kCancelled,
};
const char* to_string(SolveStatus t);

struct SolveOptions {
  int max_iterations = 50;
  double residual_tolerance_rel = 1e-7;      ///< |R|_inf <= tol * (largest node load)
  double displacement_tolerance_rel = 1e-7;  ///< max node update <= tol * grid size
  double max_step_rel = 0.1;                 ///< step limit: max node update / grid size
  int load_steps = 1;                        ///< load factors k/load_steps, k = 1..n
  bool follower_stiffness = true;            ///< include the pressure load stiffness (unsymmetric: an LU)
  double slack_stiffness_fraction = 1e-6;    ///< tangent-only stiffness of slack cords (x AE/l)
  const CancellationToken* cancel = nullptr;

  Validator validate() const;
};

struct IterationRecord {
  int iteration = 0;
  double load_factor = 1.0;
  double residual_norm_N = 0.0;  ///< |R|_inf before the update
  double max_update_m = 0.0;     ///< largest node displacement update applied
  double step_scale = 1.0;       ///< damping / line-search factor applied to the Newton step
};

struct CordState {
  int node_a = 0;
  int node_b = 0;
  CordKind kind = CordKind::kU;
  double strength_N = 0.0;     ///< AE of the cord
  double rest_length_m = 0.0;  ///< mould length
  double strain = 0.0;         ///< (l - l0) / l0, negative when compressed (slack)
  double tension_N = 0.0;      ///< paper eq. 10, 0 when slack
};

/// Principal strains of a cell from its cord strains (least-squares membrane strain fit).
struct CellStrain {
  double principal_max = 0.0;
  double principal_min = 0.0;
  double angle_from_u_rad = 0.0;  ///< direction of principal_max from the cell's u-direction
};

struct Result {
  SolveStatus termination = SolveStatus::kMaxIterations;
  std::string message;
  int iterations = 0;
  std::vector<IterationRecord> history;
  StructuredGrid positions;              ///< current node positions (GFF m)
  std::vector<Vec3> displacement_gff_m;  ///< from the mould, per node
  std::vector<CordState> cords;
  std::vector<CellStrain> cell_strains;  ///< (ni-1)*(nj-1), i fastest
  std::vector<Vec3> reactions_gff_N;     ///< per node; zero on free nodes
  double residual_norm_N = 0.0;
};

struct StepReport {
  SolveStatus status = SolveStatus::kConverged;  ///< kConverged = the update was applied
  std::string message;
  double residual_before_N = 0.0;
  double residual_after_N = 0.0;
  double max_update_m = 0.0;
  double step_scale = 1.0;
};

class Model;  // cords, strengths, supports: structure/model.h

/// A sail membrane on its mould. Holds the current shape between calls, so that a coupled
/// aero-structural loop can call relax_step once per time step.
class Membrane {
 public:
  /// Throws ValidationError naming field, value and limit if the spec or mould is bad.
  Membrane(const StructuredGrid& mould, const MembraneSpec& spec);
  ~Membrane();
  Membrane(Membrane&&) noexcept;
  Membrane& operator=(Membrane&&) noexcept;

  /// Newton iterations to equilibrium under `loads` (structure-only cases).
  Result solve_equilibrium(const NodeLoads& loads, const SolveOptions& options = {});
  /// ONE damped Newton update (0 < damping <= 1) for the coupled loop.
  StepReport relax_step(const NodeLoads& loads, double damping, const SolveOptions& options = {});

  /// Snapshot of the current state (positions, strains, tensions, reactions) under `loads`.
  Result state(const NodeLoads& loads) const;
  const StructuredGrid& mould() const;
  const StructuredGrid& current() const;
  /// Sets the current shape (e.g. a flying shape carried over from a previous trim); the
  /// mould stays the strain-free reference. One position per node (index j*ni + i), GFF m.
  /// Fixed and prescribed nodes are put back on their supports whatever is given for them.
  /// The membrane counts as started: the next solve adds no initial normal displacement.
  /// Throws ValidationError (field, value, limit) on a wrong size or a non-finite
  /// coordinate; the current shape is then unchanged.
  void set_positions(const std::vector<Vec3>& positions_gff_m);
  /// Moves the prescribed ("bent mast") nodes to new displacements from the mould.
  void set_prescribed_displacements(const std::vector<PrescribedDisplacement>& prescribed);
  /// Back to the mould (the initial normal displacement is applied again at the next solve).
  void reset();
  const Model& model() const;

 private:
  std::unique_ptr<Model> model_;
  StructuredGrid current_;
  bool started_ = false;
};

}  // namespace telltale::structure
