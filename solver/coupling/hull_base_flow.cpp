// SPDX-License-Identifier: GPL-3.0-or-later
// The hull's base flow over a run (coupling/detail/hull_base_flow.h; docs/bodies.md "The
// hull's base flow") and its stage.
#include "coupling/detail/hull_base_flow.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "bodies/body_solver.h"
#include "bodies/lee_topside.h"
#include "coupling/detail/stage.h"

namespace telltale::coupling {
namespace {

// The transom's edge as segments (the mesh edges between a transom panel and an upstream
// panel), set out 2 cm along the panels' normals so that they show over the panels.
std::vector<std::vector<Vec3>> edge_lines(const bodies::BodyMesh& mesh, const std::vector<int>& region,
                                          const std::vector<bodies::Panel>& panels) {
  const std::set<int> in(region.begin(), region.end());
  std::set<std::pair<int, int>> outside;  // the vertex pairs of the edges of non-region panels
  for (int k = 0; k < mesh.panel_count(); ++k) {
    if (in.count(k)) continue;
    const auto& p = mesh.panels[size_t(k)];
    const int n = bodies::BodyMesh::corner_count(p);
    for (int c = 0; c < n; ++c)
      outside.emplace(std::min(p[size_t(c)], p[size_t((c + 1) % n)]),
                      std::max(p[size_t(c)], p[size_t((c + 1) % n)]));
  }
  std::vector<std::vector<Vec3>> lines;
  for (int k : region) {
    const auto& p = mesh.panels[size_t(k)];
    const int n = bodies::BodyMesh::corner_count(p);
    const Vec3 out = 0.02 * panels[size_t(k)].normal;
    for (int c = 0; c < n; ++c) {
      const int a = p[size_t(c)], b = p[size_t((c + 1) % n)];
      if (outside.count({std::min(a, b), std::max(a, b)}))
        lines.push_back({mesh.vertices_gff_m[size_t(a)] + out, mesh.vertices_gff_m[size_t(b)] + out});
    }
  }
  return lines;
}

}  // namespace

HullBaseFlow::HullBaseFlow(const bodies::BaseFlowOptions& o, aero::ComponentId hull, bool mirror, double rho)
    : options_(o), hull_(hull), mirror_(mirror), rho_(rho) {}

// q_b^2: the run's |V|^2 less the wind gradient's part, over the edge's upstream panels
// (kEdge), or from the set Cp: Cp_b = (V_A(z_ref)^2 - q_b^2) / V_R^2.
double HullBaseFlow::base_speed2(const aero::BodySnapshot& h, const aero::StepResult& r,
                                 const wind::OnsetFlow& flow) const {
  const double vr2 = 2.0 * r.reference_dynamic_pressure_Pa / rho_;
  if (options_.pressure == bodies::BasePressure::kSet) return speed_ref_ * speed_ref_ - options_.cp * vr2;
  double a = 0.0, sum = 0.0;
  for (int k : edge_) {
    const size_t p = size_t(k);
    const double w =
        flow.apparent_velocity_gff_mps(h.panel_centre_gff_m[p].z()).squaredNorm() - speed_ref_ * speed_ref_;
    sum += (h.velocity_gff_mps[p].squaredNorm() - w) * h.panel_area_m2[p];
    a += h.panel_area_m2[p];
  }
  return a > 0.0 ? sum / a : speed_ref_ * speed_ref_;
}

void HullBaseFlow::start(const aero::BodySnapshot& h, const aero::UnsteadySolver& solver,
                         const wind::OnsetFlow& flow) {
  const aero::Component* c = nullptr;
  for (const aero::Component& k : solver.configuration().components())
    if (k.id == hull_) c = &k;
  if (c == nullptr) throw CouplingError("hull base flow: the hull is not a component of the lattice");
  bodies::BodySolverOptions bo;
  bo.mirror_z0 = mirror_;
  const bodies::BodySolver alone({c->body}, bo);
  std::vector<int> region = bodies::transom_panels(alone.panels(0));
  if (region.empty()) throw CouplingError("hull base flow: the hull has no transom (no panel faces aft)");
  edge_ = bodies::edge_band(c->body, alone.panels(0), region, options_.edge_band);
  if (edge_.empty())
    throw CouplingError("hull base flow: no panel within hull.base_flow_edge_band of the transom");
  double a = 0.0;
  z_ref_ = 0.0;
  for (int k : region) {
    z_ref_ += alone.panels(0)[size_t(k)].centroid_gff_m.z() * alone.panels(0)[size_t(k)].area_m2;
    a += alone.panels(0)[size_t(k)].area_m2;
  }
  z_ref_ /= a;
  speed_ref_ = flow.apparent_speed_mps(z_ref_);
  const Vec3 va = flow.apparent_velocity_gff_mps(z_ref_);
  bodies::SeparatedRegion g;
  g.model = "base flow";
  g.criterion = "sharp edge (the transom)";
  std::vector<int> topside;
  const int lee_sign = va.y() >= 0.0 ? 1 : -1;  // the cross flow leaves the hull to that side
  if (options_.lee_topside) {
    const auto rows = bodies::lee_topside_rows(c->body, alone.panels(0), region, lee_sign);
    const bodies::LeeSeparation sep = bodies::lee_topside_separation(
        rows, alone.panels(0), h.velocity_gff_mps, bodies::SeparationCriterion::kBoundaryLayer);
    topside = sep.panels;
    int laminar = 0, turbulent = 0;
    for (const std::string& k : sep.kind) laminar += k == "laminar", turbulent += k == "turbulent";
    g.criterion += " + boundary layer on the lee topside (" + std::to_string(rows.size()) +
                   " rows: " + std::to_string(turbulent) + " turbulent, " + std::to_string(laminar) +
                   " laminar separations, " + std::to_string(topside.size()) + " panels)";
    const std::set<int> in(topside.begin(), topside.end());
    std::erase_if(edge_, [&](int k) { return in.count(k) > 0; });
  }
  base_ = std::make_unique<bodies::CoupledBubble>(
      alone, va,
      topside.empty()
          ? bodies::base_flow_spec(alone, 0, region, options_.modes, speed_ref_, options_.outflow_only)
          : bodies::unfolded_base_flow_spec(alone, 0, region, topside, lee_sign, options_.modes, speed_ref_,
                                            options_.outflow_only));
  region.insert(region.end(), topside.begin(), topside.end());
  g.panels = region;
  g.stagnation_deg = std::atan2(va.y(), va.x()) * 180.0 / M_PI;  // the apparent wind's direction there
  g.z_min_m = 1e300;
  g.z_max_m = -1e300;
  for (int k : region) {
    g.z_min_m = std::min(g.z_min_m, h.panel_centre_gff_m[size_t(k)].z());
    g.z_max_m = std::max(g.z_max_m, h.panel_centre_gff_m[size_t(k)].z());
  }
  g.separation_lines_gff_m = edge_lines(c->body, region, alone.panels(0));
  region_ = std::move(g);
}

void HullBaseFlow::after_step(aero::StepResult& r, aero::UnsteadySolver& solver,
                              const wind::OnsetFlow& flow) {
  aero::BodySnapshot* hp = nullptr;
  for (aero::BodySnapshot& b : r.bodies)
    if (b.component == hull_) hp = &b;
  if (hp == nullptr) throw CouplingError("hull base flow: no aero results for the hull's component");
  aero::BodySnapshot& h = *hp;
  if (applied_.empty()) applied_.assign(h.cp.size(), 0.0);
  if (!base_ && r.step < options_.from_step) return;
  const bool starting = !base_;
  if (starting) start(h, solver, flow);
  bodies::SeparatedRegion& g = *region_;
  const auto& spec = base_->spec();
  // The region as this step's flow has it (the outflow it was solved with).
  const double vr2 = 2.0 * r.reference_dynamic_pressure_Pa / rho_;
  // At the start the edge's wall flow still turns the transom's corner (its singular
  // suction peak): the first outflow holds the paper's "Base Cp ~ 0" (its Figure 3). Then
  // q_b follows the edge band's speed, relaxed: that speed falls steeply as q_b rises
  // (bodies/base_flow.cpp), so taking it whole each step would oscillate.
  if (options_.pressure == bodies::BasePressure::kSet) {
    q_ = std::sqrt(std::max(base_speed2(h, r, flow), 0.0));
  } else if (starting) {
    q_ = speed_ref_;
  } else {
    const double q2 = base_speed2(h, r, flow);
    if (q2 > 0.0) q_ += options_.relaxation * (std::sqrt(q2) - q_);
  }
  g.cp = (speed_ref_ * speed_ref_ - q_ * q_) / vr2;
  double a = 0.0, sum = 0.0, net = 0.0;
  std::vector<double> w;
  std::vector<Vec3> t;
  g.outflow_mps.clear();
  for (int k : spec.panels) {
    const size_t p = size_t(k);
    g.outflow_mps.push_back(applied_[p]);
    net += applied_[p] * h.panel_area_m2[p];
    sum += (h.cp[p] - g.cp) * (h.cp[p] - g.cp) * h.panel_area_m2[p];
    a += h.panel_area_m2[p];
    w.push_back(flow.apparent_velocity_gff_mps(h.panel_centre_gff_m[p].z()).squaredNorm() -
                speed_ref_ * speed_ref_);
    const Vec3& v = h.velocity_gff_mps[p];
    t.push_back(v - v.dot(h.normal_gff[p]) * h.normal_gff[p]);
  }
  g.net_outflow_m3ps = net;
  g.cp_rms_deviation = std::sqrt(sum / a);
  h.separated = g;
  // The next step's outflow.
  if (q_ > 0.0) base_->set_condition(w, q_);
  base_->update(t, options_.relaxation);
  std::fill(applied_.begin(), applied_.end(), 0.0);
  for (size_t q = 0; q < spec.panels.size(); ++q) applied_[size_t(spec.panels[q])] = base_->outflow_mps()[q];
  solver.set_transpiration(hull_, applied_);
}

namespace {

// After the aero stage: the base's outflow for the next step.
class HullBaseFlowStage final : public Stage {
 public:
  HullBaseFlowStage(const bodies::BaseFlowOptions& o, aero::ComponentId id, const aero::Options& a)
      : base_(o, id, a.mirror, a.air_density_kgm3) {}
  void step(StepContext& ctx) override {
    if (ctx.aero) base_.after_step(*ctx.aero, *ctx.run.solver, *ctx.run.flow);
  }

 private:
  HullBaseFlow base_;
};

}  // namespace

std::unique_ptr<Stage> make_hull_base_flow_stage(const RunState& run) {
  if (!run.c.hull || !run.c.hull->base_flow.enabled || !run.solver) return nullptr;
  const std::optional<aero::ComponentId> id = body_component(run, kHullBodyName);
  return id ? std::make_unique<HullBaseFlowStage>(run.c.hull->base_flow, *id, run.c.aero) : nullptr;
}

}  // namespace telltale::coupling
