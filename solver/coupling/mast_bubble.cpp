// SPDX-License-Identifier: GPL-3.0-or-later
// The mast's lee bubble over a run (coupling/detail/mast_bubble.h; docs/bodies.md "The
// mast's lee bubble in a run") and its stage.
#include "coupling/detail/mast_bubble.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string>

#include "bodies/body_solver.h"
#include "bodies/mast_separation.h"
#include "coupling/detail/stage.h"

namespace telltale::coupling {
namespace {

constexpr double kDeg = 180.0 / M_PI;

const aero::BodySnapshot& mast_of(const aero::StepResult& r, aero::ComponentId id) {
  const aero::BodySnapshot* m = r.body(id);
  if (m == nullptr) throw CouplingError("mast bubble: no aero results for the mast's component");
  return *m;
}

// The separation angle on one side of the mid-height ring (sign +1: theta > 0) by
// `criterion` (bodies::ring_separation: Stratford's, or the boundary layer's first separation).
std::optional<double> criterion_side(const aero::BodySnapshot& m, double z, const Vec3& along, int sign,
                                     bodies::SeparationCriterion criterion, std::string& kind) {
  const auto ring = bodies::mast_ring(m.panel_centre_gff_m, m.normal_gff, z, along);
  return bodies::ring_separation(ring, m.panel_centre_gff_m, m.normal_gff, m.velocity_gff_mps, sign,
                                 criterion, kind);
}

// A line on the mast's surface at angle theta (from the stagnation line about `along`) up
// the rings between z0 and z1: between the two centroids of each ring that straddle it, set
// out by 2 % of the ring's size so that it shows over the panels.
std::vector<Vec3> line_at(const aero::BodySnapshot& m, double theta, double z0, double z1,
                          const Vec3& along) {
  std::map<long, std::vector<std::pair<double, size_t>>> rings;  // by height in 0.1 mm
  for (size_t p = 0; p < m.cp.size(); ++p) {
    const double z = m.panel_centre_gff_m[p].z();
    if (std::abs(m.normal_gff[p].z()) > 1e-6 || z < z0 - 1e-9 || z > z1 + 1e-9) continue;
    rings[std::lround(z * 1e4)].emplace_back(bodies::angle_from_stagnation(m.normal_gff[p], along), p);
  }
  std::vector<Vec3> line;
  for (auto& [key, ring] : rings) {
    (void)key;
    std::sort(ring.begin(), ring.end());
    Vec3 centre = Vec3::Zero();
    for (const auto& e : ring) centre += m.panel_centre_gff_m[e.second];
    centre /= double(ring.size());
    for (size_t k = 0; k < ring.size(); ++k) {
      const auto& a = ring[k];
      const auto& b = ring[(k + 1) % ring.size()];
      double tb = b.first;
      if (k + 1 == ring.size()) tb += 2.0 * M_PI;
      double t = theta;
      while (t < a.first) t += 2.0 * M_PI;
      while (t >= a.first + 2.0 * M_PI) t -= 2.0 * M_PI;
      if (t < a.first || t > tb) continue;
      const double f = (t - a.first) / (tb - a.first);
      const Vec3 q = (1.0 - f) * m.panel_centre_gff_m[a.second] + f * m.panel_centre_gff_m[b.second];
      line.push_back(centre + 1.02 * (q - centre));
      break;
    }
  }
  return line;
}

}  // namespace

MastBubble::MastBubble(const bodies::LeeBubbleOptions& o, aero::ComponentId mast, bool mirror, double rho)
    : options_(o), mast_(mast), mirror_(mirror), rho_(rho) {}

void MastBubble::start(const aero::BodySnapshot& m, const aero::UnsteadySolver& solver,
                       const wind::OnsetFlow& flow) {
  const aero::Component* c = nullptr;
  for (const aero::Component& k : solver.configuration().components())
    if (k.id == mast_) c = &k;
  if (c == nullptr) throw CouplingError("mast bubble: the mast is not a component of the lattice");
  const bodies::BodyMesh& mesh = c->body;
  z_lo_ = 1e300;
  z_top_ = -1e300;
  for (const Vec3& v : mesh.vertices_gff_m) {
    z_lo_ = std::min(z_lo_, v.z());
    z_top_ = std::max(z_top_, v.z());
  }
  z_mid_ = 0.5 * (z_lo_ + z_top_);
  speed_mid_ = flow.apparent_speed_mps(z_mid_);
  // The stagnation line at mid-height: the highest Cp on the ring's front half (about the
  // apparent wind; the back's high Cp is the main's luff's own stagnation just behind).
  const Vec3 va = flow.apparent_velocity_gff_mps(z_mid_);
  const Vec3 wind_along = Vec3(va.x(), va.y(), 0.0).normalized();
  const auto front = bodies::mast_ring(m.panel_centre_gff_m, m.normal_gff, z_mid_, wind_along);
  size_t best = 0;
  double cp_max = -1e300;
  for (size_t k = 0; k < front.size(); ++k) {
    const size_t p = front[k].second;
    if (m.normal_gff[p].dot(va) < 0.0 && m.cp[p] > cp_max) {
      cp_max = m.cp[p];
      best = k;
    }
  }
  // Between the panels: the vertex of the parabola through the Cp of the highest and its
  // two neighbours round the ring, against the normals' direction.
  auto phi = [&](size_t k) {
    const Vec3& n = m.normal_gff[front[k % front.size()].second];
    return std::atan2(n.y(), n.x());
  };
  auto cp_at = [&](size_t k) { return m.cp[front[k % front.size()].second]; };
  const size_t nb = front.size(), ia = (best + nb - 1) % nb, ic = (best + 1) % nb;
  const double p0 = phi(best), pa = p0 + std::remainder(phi(ia) - p0, 2.0 * M_PI),
               pc = p0 + std::remainder(phi(ic) - p0, 2.0 * M_PI);
  const double ya = cp_at(ia), y0 = cp_at(best), yc = cp_at(ic);
  const double den = (pa - p0) * (pa - pc) * (p0 - pc);
  const double A = (pc * (y0 - ya) + p0 * (ya - yc) + pa * (yc - y0)) / den;
  const double B = (pc * pc * (ya - y0) + p0 * p0 * (yc - ya) + pa * pa * (y0 - yc)) / den;
  const double p_stag =
      den != 0.0 && A < 0.0 ? std::clamp(-B / (2.0 * A), std::min(pa, pc), std::max(pa, pc)) : p0;
  along_ = Vec3(-std::cos(p_stag), -std::sin(p_stag), 0.0);
  std::array<double, 2> sep{options_.separation_deg / kDeg, options_.separation_deg / kDeg};
  criterion_ = "angle";
  if (options_.criterion != bodies::SeparationCriterion::kAngle) {
    const bool layer = options_.criterion == bodies::SeparationCriterion::kBoundaryLayer;
    criterion_ = layer ? "boundary layer" : "stratford";
    for (int side = 0; side < 2; ++side) {
      std::string kind;
      const std::optional<double> t =
          criterion_side(m, z_mid_, along_, side == 0 ? -1 : 1, options_.criterion, kind);
      const char* name = side == 0 ? " (port: " : " (starboard: ";
      if (t)
        sep[size_t(side)] = *t;
      else
        criterion_ += std::string(name) + "not reached, the set angle)";
      if (t && layer) criterion_ += std::string(name) + kind + ")";
    }
  }
  potential_ = sep;
  lo_ = {-1e300, -1e300};
  hi_ = {1e300, 1e300};
  line_iterations_ = 0;
  line_state_.clear();
  following_ = options_.line_fixed_point && options_.criterion == bodies::SeparationCriterion::kBoundaryLayer;
  if (following_) line_state_ = "; lines on the bubble's flow: started";
  bodies::BodySolverOptions bo;
  bo.mirror_z0 = mirror_;
  alone_ = std::make_unique<bodies::BodySolver>(std::vector<bodies::BodyMesh>{mesh}, bo);
  build(m, flow, sep);
}

void MastBubble::build(const aero::BodySnapshot& m, const wind::OnsetFlow& flow,
                       const std::array<double, 2>& sep) {
  const Vec3 onset = speed_mid_ * along_;
  bodies::SeparatedRegion region;
  region.model = "lee bubble";
  region.stagnation_deg = std::atan2(onset.y(), onset.x()) * kDeg;
  region.criterion = criterion_ + line_state_;
  region.separation_deg = {sep[0] * kDeg, sep[1] * kDeg};
  sep_ = sep;
  const bodies::BodySolver& alone = *alone_;
  bodies::BubbleSpec spec =
      bodies::mast_lee_bubble(alone, 0, onset, Vec3(0.0, 0.0, z_lo_), sep, z_top_ - options_.top_gap_m);
  spec.modes_u = options_.modes_across;
  spec.modes_v = options_.modes_along;
  // The bubble's pressure: the run's static pressure constant over it, at the flow's next
  // to the separation lines (|u| >= 0.8).
  std::vector<double> w;
  double a = 0.0, q2 = 0.0;
  for (size_t q = 0; q < spec.panels.size(); ++q) {
    const size_t p = size_t(spec.panels[q]);
    w.push_back(flow.apparent_velocity_gff_mps(m.panel_centre_gff_m[p].z()).squaredNorm() -
                speed_mid_ * speed_mid_);
    if (std::abs(spec.coordinates[q].x()) < 0.8) continue;
    q2 += (m.velocity_gff_mps[p].squaredNorm() - w.back()) * m.panel_area_m2[p];
    a += m.panel_area_m2[p];
  }
  double qb = a > 0.0 && q2 > 0.0 ? std::sqrt(q2 / a) : speed_mid_;
  // A set Cp (a measured base's) against the apparent wind at mid-height: docs/bodies.md
  // "The open wake's base pressure".
  const bool set = options_.pressure == bodies::BubblePressure::kSet;
  if (set) qb = speed_mid_ * std::sqrt(1.0 - options_.cp);
  if (options_.open_wake) {  // docs/bodies.md "An open wake behind the mast"
    spec.net_zero = false;   // the wake's fluid leaves downstream
    spec.recovery_u = 0.0;   // no closure on the mast: the pressure held to the rear line
    spec.set_speed_mps = qb;
    spec.outflow_only = true;  // a wake source only blows out (Parkinson & Jandali's sources)
  }
  auto bubble = std::make_unique<bodies::CoupledBubble>(alone, onset, spec);
  if (bubble_) bubble->carry_modes(*bubble_);  // lines moved: the outflow keeps its shape
  bubble_ = std::move(bubble);
  if (set || options_.open_wake || (a > 0.0 && q2 > 0.0)) bubble_->set_condition(w, qb);
  offset_ = w;
  region.panels = spec.panels;
  region.z_min_m = 1e300;
  region.z_max_m = -1e300;
  for (int p : spec.panels) {
    region.z_min_m = std::min(region.z_min_m, m.panel_centre_gff_m[size_t(p)].z());
    region.z_max_m = std::max(region.z_max_m, m.panel_centre_gff_m[size_t(p)].z());
  }
  region.separation_lines_gff_m = {line_at(m, -sep[0], region.z_min_m, region.z_max_m, along_),
                                   line_at(m, sep[1], region.z_min_m, region.z_max_m, along_)};
  for (double z : {region.z_min_m, region.z_max_m}) {  // round the lee from one line to the other
    std::vector<Vec3> arc;
    const double from = sep[1], to = 2.0 * M_PI - sep[0];
    const int n = std::max(2, int(std::ceil((to - from) / (5.0 / kDeg))));
    for (int k = 0; k <= n; ++k) {
      const std::vector<Vec3> p = line_at(m, from + (to - from) * k / n, z, z, along_);
      arc.insert(arc.end(), p.begin(), p.end());
    }
    region.edges_gff_m.push_back(std::move(arc));
  }
  region_ = std::move(region);
}

// The mean speed at the two lines on the mid-height ring (linear in the angle between the
// centroids that straddle each), less the wind gradient's offset there (none at mid-height).
double MastBubble::line_speed(const aero::BodySnapshot& m) const {
  const auto ring = bodies::mast_ring(m.panel_centre_gff_m, m.normal_gff, z_mid_, along_);
  double q = 0.0;
  for (int side = 0; side < 2; ++side) {
    const double t = (side == 0 ? -1.0 : 1.0) * sep_[size_t(side)];
    std::vector<std::pair<double, double>> s;  // (angle on this side, tangential speed)
    for (const auto& [a, p] : ring) {
      if (a * t <= 0.0) continue;
      const Vec3& v = m.velocity_gff_mps[p];
      const Vec3& n = m.normal_gff[p];
      s.emplace_back(std::abs(a), (v - v.dot(n) * n).norm());
    }
    std::sort(s.begin(), s.end());
    double u = s.empty() ? speed_mid_ : s.back().second;
    for (size_t k = 1; k < s.size(); ++k)
      if (std::abs(t) <= s[k].first) {
        const double f = std::clamp((std::abs(t) - s[k - 1].first) / (s[k].first - s[k - 1].first), 0.0, 1.0);
        u = (1.0 - f) * s[k - 1].second + f * s[k].second;
        break;
      }
    q += 0.5 * u;
  }
  return q;
}

// The layer marched again on this step's flow (the bubble's): each line moved by the
// iteration's relaxation toward the layer's, inside its bracket (bodies::SeparationIteration,
// as mast_separation_fixed_point), until both are within its tolerance or its cap.
bool MastBubble::follow_lines(const aero::BodySnapshot& m) {
  const bodies::SeparationIteration it;
  ++line_iterations_;
  std::array<double, 2> next = sep_;
  bool done = true, moved = false;
  for (size_t side = 0; side < 2; ++side) {
    std::string kind;
    const std::optional<double> t = criterion_side(m, z_mid_, along_, side == 0 ? -1 : 1,
                                                   bodies::SeparationCriterion::kBoundaryLayer, kind);
    if (!t) continue;  // not reached on the bubble's flow: the line stays
    const double d = *t - sep_[side];
    (d > 0.0 ? lo_ : hi_)[side] = sep_[side];
    if (std::abs(d) * kDeg <= it.tolerance_deg || (hi_[side] - lo_[side]) * kDeg <= it.tolerance_deg)
      continue;
    done = false;
    const double step = sep_[side] + it.relaxation * d;
    next[side] = step > lo_[side] && step < hi_[side] ? step : 0.5 * (lo_[side] + hi_[side]);
    moved = moved || std::abs(next[side] - sep_[side]) * kDeg > 1e-9;
  }
  std::ostringstream os;
  os << "; lines on the bubble's flow: " << (done ? "converged" : "moving") << " at iteration "
     << line_iterations_ << " (from " << potential_[0] * kDeg << " / " << potential_[1] * kDeg << " deg)";
  if (!done && line_iterations_ >= it.max_iterations) {
    os << ", not converged: the cap of " << it.max_iterations << " iterations";
    done = true;
  }
  line_state_ = os.str();
  if (done) following_ = false;
  if (!moved) region_->criterion = criterion_ + line_state_;
  if (moved) sep_ = next;
  return moved;
}

void MastBubble::after_step(aero::StepResult& r, aero::UnsteadySolver& solver, const wind::OnsetFlow& flow) {
  aero::BodySnapshot* mp = nullptr;
  for (aero::BodySnapshot& b : r.bodies)
    if (b.component == mast_) mp = &b;
  if (mp == nullptr) (void)mast_of(r, mast_);  // throws
  aero::BodySnapshot& m = *mp;
  if (applied_.empty()) applied_.assign(m.cp.size(), 0.0);
  const bool starting = bubble_ ? restart_ : r.step >= options_.from_step;
  if (starting) {
    restart_ = false;
    start(m, solver, flow);
  } else if (bubble_ && following_ && settled_ && follow_lines(m)) {
    build(m, flow, sep_);
    settled_ = false;
  } else if (bubble_) {
    std::vector<Vec3> t;
    for (int p : bubble_->spec().panels) {
      const Vec3& v = m.velocity_gff_mps[size_t(p)];
      const Vec3& n = m.normal_gff[size_t(p)];
      t.push_back(v - v.dot(n) * n);
    }
    const std::vector<double> before = bubble_->outflow_mps();
    if (options_.open_wake && options_.pressure != bodies::BubblePressure::kSet) {
      // Free-streamline: the wake holds the lines' speed in the run's own flow (relaxed,
      // as the modes: taken at once it oscillates, the lines' speed falling as q_b rises).
      const double q = bubble_->bubble_speed_mps();
      bubble_->set_condition(offset_, q + options_.relaxation * (line_speed(m) - q));
    }
    bubble_->update(t, options_.relaxation);
    // The lines are marched again only on a flow whose outflow has settled (its change this
    // step below 1 % of its largest value): on the start's outflow the layer finds the wall
    // flow's lines and the iteration would stop there.
    double change = 0.0, largest = 0.0;
    for (size_t q = 0; q < before.size(); ++q) {
      change = std::max(change, std::abs(bubble_->outflow_mps()[q] - before[q]));
      largest = std::max(largest, std::abs(bubble_->outflow_mps()[q]));
    }
    settled_ = change <= 0.01 * largest;
  }
  if (!bubble_) return;
  // The region as this step's flow has it (the outflow it was solved with), then the next
  // step's outflow.
  bodies::SeparatedRegion& g = *region_;
  const auto& spec = bubble_->spec();
  const double qb = bubble_->bubble_speed_mps();
  g.cp = (speed_mid_ * speed_mid_ - qb * qb) / (2.0 * r.reference_dynamic_pressure_Pa / rho_);
  double a = 0.0, sum = 0.0, net = 0.0;
  g.outflow_mps.clear();
  for (size_t q = 0; q < spec.panels.size(); ++q) {
    const size_t p = size_t(spec.panels[q]);
    g.outflow_mps.push_back(applied_[p]);
    net += applied_[p] * m.panel_area_m2[p];
    if (std::abs(spec.coordinates[q].x()) < spec.recovery_u) continue;
    sum += (m.cp[p] - g.cp) * (m.cp[p] - g.cp) * m.panel_area_m2[p];
    a += m.panel_area_m2[p];
  }
  g.net_outflow_m3ps = net;
  g.cp_rms_deviation = a > 0.0 ? std::sqrt(sum / a) : 0.0;
  m.separated = g;
  std::fill(applied_.begin(), applied_.end(), 0.0);
  for (size_t q = 0; q < spec.panels.size(); ++q)
    applied_[size_t(spec.panels[q])] = bubble_->outflow_mps()[q];
  solver.set_transpiration(mast_, applied_);
}

namespace {

// After the aero stage: the bubble's outflow for the next step.
class MastBubbleStage final : public Stage {
 public:
  MastBubbleStage(const bodies::LeeBubbleOptions& o, aero::ComponentId id, const aero::Options& a)
      : bubble_(o, id, a.mirror, a.air_density_kgm3) {}
  void step(StepContext& ctx) override {
    if (ctx.aero) bubble_.after_step(*ctx.aero, *ctx.run.solver, *ctx.run.flow);
  }
  void retrim(RunState&) override { bubble_.restart(); }

 private:
  MastBubble bubble_;
};

}  // namespace

std::unique_ptr<Stage> make_mast_bubble_stage(const RunState& run) {
  if (!run.c.mast || !run.c.mast->bubble.enabled || !run.solver) return nullptr;
  const std::optional<aero::ComponentId> id = body_component(run, kMastBodyName);
  return id ? std::make_unique<MastBubbleStage>(run.c.mast->bubble, *id, run.c.aero) : nullptr;
}

}  // namespace telltale::coupling
