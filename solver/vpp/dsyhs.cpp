// SPDX-License-Identifier: GPL-3.0-or-later
// Coefficient tables: docs/vpp.md §2 (each checked there against a second public source).
#include "vpp/dsyhs.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/constants.h"
#include "geometry/interp.h"

namespace telltale::vpp {
namespace {

using constants::kGravity_ms2;

// Keuning & Katgert (2008), docs/vpp.md §2.1: rows a0..a7, columns Fn 0.15 ... 0.75.
// a4 at Fn 0.60 is 0.6123 and a3 at Fn 0.50 is 0.8726 (the majority values; two public
// copies carry the typos 0.6132 and 0.8762).
constexpr double kA[8][13] = {
    {-0.0005, -0.0003, -0.0002, -0.0009, -0.0026, -0.0064, -0.0218, -0.0388, -0.0347, -0.0361, 0.0008, 0.0108,
     0.1023},
    {0.0023, 0.0059, -0.0156, 0.0016, -0.0567, -0.4034, -0.5261, -0.5986, -0.4764, 0.0037, 0.3728, -0.1238,
     0.7726},
    {-0.0086, -0.0064, 0.0031, 0.0337, 0.0446, -0.1250, -0.2945, -0.3038, -0.2361, -0.2960, -0.3667, -0.2026,
     0.5040},
    {-0.0015, 0.0070, -0.0021, -0.0285, -0.1091, 0.0273, 0.2485, 0.6033, 0.8726, 0.9661, 1.3957, 1.1282,
     1.7867},
    {0.0061, 0.0014, -0.0070, -0.0367, -0.0707, -0.1341, -0.2428, -0.0430, 0.4219, 0.6123, 1.0343, 1.1836,
     2.1934},
    {0.0010, 0.0013, 0.0148, 0.0218, 0.0914, 0.3578, 0.6293, 0.8332, 0.8990, 0.7534, 0.3230, 0.4973, -1.5479},
    {0.0001, 0.0005, 0.0010, 0.0015, 0.0021, 0.0045, 0.0081, 0.0106, 0.0096, 0.0100, 0.0072, 0.0038, -0.0115},
    {0.0052, -0.0020, -0.0043, -0.0172, -0.0078, 0.1115, 0.2086, 0.1336, -0.2272, -0.3352, -0.4632, -0.4477,
     -0.0977},
};

// Keuning & Sonnenberg (1998) heeled-hull delta at 20 deg, docs/vpp.md §2.3: u0..u5 at
// Fn 0.25 ... 0.55, all times 1e-3.
constexpr double kHeelFn[7] = {0.25, 0.30, 0.35, 0.40, 0.45, 0.50, 0.55};
constexpr double kU[6][7] = {
    {-0.0268, 0.6628, 1.6433, -0.8659, -3.2715, -0.1976, 1.5873},
    {-0.0014, -0.0632, -0.2144, -0.0354, 0.1372, -0.1480, -0.3749},
    {-0.0057, -0.0699, -0.1640, 0.2226, 0.5547, -0.6593, -0.7105},
    {0.0016, 0.0069, 0.0199, 0.0188, 0.0268, 0.1862, 0.2146},
    {-0.0070, 0.0459, -0.0540, -0.5800, -1.0064, -0.7489, -0.4818},
    {-0.0017, -0.0004, -0.0268, -0.1133, -0.2026, -0.1648, -0.1174},
};

// Keuning & Sonnenberg (1998) keel residuary resistance, docs/vpp.md §2.3: A0..A3 at
// Fn 0.20 ... 0.60.
constexpr double kKeelFn[9] = {0.20, 0.25, 0.30, 0.35, 0.40, 0.45, 0.50, 0.55, 0.60};
constexpr double kKeelA[4][9] = {
    {-0.00104, -0.00550, -0.01110, -0.00713, -0.03581, -0.00470, 0.00553, 0.04822, 0.01021},
    {0.00172, 0.00597, 0.01421, 0.02632, 0.08649, 0.11592, 0.07371, 0.00660, 0.14173},
    {0.00117, 0.00390, 0.00069, -0.00232, 0.00999, -0.00064, 0.05991, 0.07048, 0.06409},
    {-0.00008, -0.00009, 0.00021, 0.00039, 0.00017, 0.00035, -0.00114, -0.00035, -0.00192},
};

// Keuning & Sonnenberg (1998) effective draught, docs/vpp.md §2.4: rows heel 0, 10, 20,
// 30 deg; Te/T = (A1 Tc/T + A2 (Tc/T)^2 + A3 Bwl/Tc + A4 TR) (B0 + B1 Fn).
constexpr double kTeHeelDeg[4] = {0.0, 10.0, 20.0, 30.0};
constexpr double kTeA[4][4] = {{3.7455, -3.6246, 0.0589, -0.0296},
                               {4.4892, -4.8454, 0.0294, -0.0176},
                               {3.9592, -3.9804, 0.0283, -0.0075},
                               {3.4891, -2.9577, 0.0250, -0.0272}};
constexpr double kTeB[4][2] = {{1.2306, -0.7256}, {1.4231, -1.2971}, {1.5450, -1.5622}, {1.4744, -1.3499}};

// Linear interpolation in a table with x ascending; end values held outside.
double table_linear(const double* x, const double* y, size_t n, double at) {
  if (at <= x[0]) return y[0];
  if (at >= x[n - 1]) return y[n - 1];
  size_t k = 1;
  while (x[k] < at) ++k;
  const double t = (at - x[k - 1]) / (x[k] - x[k - 1]);
  return y[k - 1] + t * (y[k] - y[k - 1]);
}

double froude_speed_mps(const Hull& h, double fn) {
  return fn * std::sqrt(kGravity_ms2 * h.lwl_m);
}

}  // namespace

double ittc57_cf(double reynolds) {
  if (!(reynolds > 100.0))
    throw std::invalid_argument("ittc57_cf: Re = " + std::to_string(reynolds) + ", needs Re > 100");
  const double d = std::log10(reynolds) - 2.0;
  return 0.075 / (d * d);
}

double dsyhs_wetted_area_m2(const Hull& h) {
  return (1.97 + 0.171 * h.bwl_m / h.tc_m) * std::cbrt(0.65 / h.cm) * std::sqrt(h.volume_m3 * h.lwl_m);
}

double canoe_wetted_area_m2(const Hull& h) {
  return h.wetted_area_m2 > 0.0 ? h.wetted_area_m2 : dsyhs_wetted_area_m2(h);
}

HullResiduary::HullResiduary(const Hull& h, const Water& water)
    : weight_N_(water.rho_kgm3 * kGravity_ms2 * h.volume_m3) {
  const double vol13 = std::cbrt(h.volume_m3);
  const double x[8] = {1.0,
                       h.lcb_fraction,
                       h.cp,
                       vol13 * vol13 / h.waterplane_area_m2,
                       h.bwl_m / h.lwl_m,
                       h.lcb_fraction / h.lcf_fraction,
                       h.bwl_m / h.tc_m,
                       h.cm};
  ratio_[0] = 0.0;
  for (size_t k = 1; k < kFn.size(); ++k) {
    double shape = 0.0;
    for (int i = 1; i < 8; ++i) shape += kA[i][k - 1] * x[i];
    ratio_[k] = kA[0][k - 1] + shape * vol13 / h.lwl_m;
  }
  curve_ = geometry::MonotoneCubic(std::vector<double>(kFn.begin(), kFn.end()),
                                   std::vector<double>(ratio_.begin(), ratio_.end()));
}

double HullResiduary::resistance_N(double fn) const {
  if (!(fn >= 0.0 && fn <= kFnMax))
    throw std::out_of_range("HullResiduary: Fn = " + std::to_string(fn) + ", valid 0 <= Fn <= 0.75");
  return std::max(0.0, weight_N_ * curve_(fn));
}

double hull_residuary_heel_delta_N(const Hull& h, double fn, double heel_rad, const Water& water) {
  if (fn < kHeelFn[0]) return 0.0;
  const double lcb_pct = (0.5 - h.lcb_fraction) * 100.0;  // "-x.y % of Lwl" form, docs/vpp.md §2.3
  const double bt = h.bwl_m / h.tc_m;
  const double x[6] = {1.0, h.lwl_m / h.bwl_m, bt, bt * bt, lcb_pct, lcb_pct * lcb_pct};
  double at_node[7];
  for (int k = 0; k < 7; ++k) {
    at_node[k] = 0.0;
    for (int i = 0; i < 6; ++i) at_node[k] += kU[i][k] * x[i];
    at_node[k] *= 1e-3;
  }
  const double at20 = table_linear(kHeelFn, at_node, 7, fn) * water.rho_kgm3 * kGravity_ms2 * h.volume_m3;
  return std::max(0.0, at20) * 6.0 * std::pow(std::abs(heel_rad), 1.7);
}

double keel_residuary_N(const Boat& b, double fn, const Water& water) {
  const Hull& h = b.hull;
  const double vk = b.keel.volume_m3;
  const double x[4] = {1.0, b.total_draught_m() / h.bwl_m,
                       (h.tc_m + b.keel.cb_depth_below_hull_m) / std::cbrt(vk), h.volume_m3 / vk};
  double at_node[9];
  for (int k = 0; k < 9; ++k) {
    at_node[k] = 0.0;
    for (int i = 0; i < 4; ++i) at_node[k] += kKeelA[i][k] * x[i];
  }
  double ratio = fn >= kKeelFn[0] ? table_linear(kKeelFn, at_node, 9, fn) : at_node[0] * fn / kKeelFn[0];
  return std::max(0.0, ratio * water.rho_kgm3 * kGravity_ms2 * vk);
}

double keel_residuary_heel_delta_N(const Boat& b, double fn, double heel_rad, const Water& water) {
  const Hull& h = b.hull;
  const double t = b.total_draught_m();
  const double ch = -3.5837 * h.tc_m / t - 0.0518 * h.bwl_m / h.tc_m + 0.5958 * h.bwl_m / t +
                    0.2055 * h.lwl_m / std::cbrt(h.volume_m3);
  return water.rho_kgm3 * kGravity_ms2 * b.keel.volume_m3 * ch * fn * fn * std::abs(heel_rad);
}

double hull_viscous_heel_delta_N(const Boat& b, double speed_mps, double heel_rad, const Water& water) {
  const Hull& h = b.hull;
  const double t = b.total_draught_m();
  const double ch =
      (6.747 * h.tc_m / t + 2.517 * h.bwl_m / h.tc_m + 3.710 * (h.bwl_m / h.tc_m) * (h.tc_m / t)) * 1e-3;
  const double fn = speed_mps / std::sqrt(kGravity_ms2 * h.lwl_m);
  return 0.5 * water.rho_kgm3 * speed_mps * speed_mps * canoe_wetted_area_m2(h) * ch * fn * fn *
         std::abs(heel_rad);
}

double effective_draught_m(const Boat& b, double fn, double heel_rad) {
  const Hull& h = b.hull;
  const double t = b.total_draught_m();
  const double taper = b.keel.tip_chord_m / b.keel.root_chord_m;
  const double x[4] = {h.tc_m / t, (h.tc_m / t) * (h.tc_m / t), h.bwl_m / h.tc_m, taper};
  std::vector<double> heel(kTeHeelDeg, kTeHeelDeg + 4), te(4);
  for (int k = 0; k < 4; ++k) {
    double geo = 0.0;
    for (int i = 0; i < 4; ++i) geo += kTeA[k][i] * x[i];
    te[k] = t * geo * (kTeB[k][0] + kTeB[k][1] * fn);
  }
  const double heel_deg = std::abs(heel_rad) / constants::kDegToRad;
  return geometry::MonotoneCubic(std::move(heel), std::move(te))(heel_deg);
}

double induced_resistance_N(const Boat& b, double heeling_force_N, double speed_mps, double heel_rad,
                            const Water& water) {
  // Below Fn 0.2 the speed in the denominator is replaced by a C1 parabola through
  // (0, V_f / 2) and tangent at V_f (Fn 0.2): Ri = Fh^2 / V^2 has no physical meaning
  // as V -> 0 (the regression's data start at Fn 0.2) and would forbid any low-speed
  // equilibrium.
  const double vf = froude_speed_mps(b.hull, 0.2);
  const double v = speed_mps < vf ? speed_mps * speed_mps / (2.0 * vf) + 0.5 * vf : speed_mps;
  const double fn = speed_mps / std::sqrt(kGravity_ms2 * b.hull.lwl_m);
  const double te = effective_draught_m(b, fn, heel_rad);
  return heeling_force_N * heeling_force_N / (constants::kPi * te * te * 0.5 * water.rho_kgm3 * v * v);
}

}  // namespace telltale::vpp
