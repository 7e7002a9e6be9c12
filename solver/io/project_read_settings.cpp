// SPDX-License-Identifier: GPL-3.0-or-later
// JSON -> coupling::Case: trim, wind, aero and coupling settings, prescribed pressure, outputs.
#include "io/project_read.h"

namespace telltale::io::detail {
namespace {

void read_trim(JsonReader r, coupling::Case& c) {
  c.attitude.heel_deg = r.number("heel_deg", -60.0, 60.0, "deg", 0.0);
  c.attitude.leeway_deg = r.number("leeway_deg", -20.0, 20.0, "deg", 0.0);
  for (auto& s : r.objects("sails", 0, 8)) {
    coupling::SailTrim t;
    t.sheeting_delta_deg = s.number("sheeting_delta_deg", -45.0, 45.0, "deg", 0.0);
    t.twist_delta_deg = s.number("twist_delta_deg", -45.0, 45.0, "deg", 0.0);
    t.camber_scale = s.number("camber_scale", 0.0, 3.0, "", 1.0);
    c.trims.push_back(t);
  }
}

void read_wind(JsonReader r, wind::WindSpec& w) {
  w.mode = read_enum(r, "mode", kWindMode, w.mode);
  w.true_wind_speed_mps = r.number("true_wind_speed_mps", 0.0, 60.0, "m/s", w.true_wind_speed_mps);
  w.reference_height_m = r.number("reference_height_m", 0.1, 200.0, "m", w.reference_height_m);
  w.true_wind_angle_deg = r.number("true_wind_angle_deg", -180.0, 180.0, "deg", w.true_wind_angle_deg);
  w.boat_speed_mps = r.number("boat_speed_mps", 0.0, 30.0, "m/s", w.boat_speed_mps);
  w.apparent_angle_deg = r.number("apparent_angle_deg", -180.0, 180.0, "deg", w.apparent_angle_deg);
  w.apparent_speed_mps = r.number("apparent_speed_mps", 0.0, 80.0, "m/s", w.apparent_speed_mps);
  auto g = r.object("gradient");
  w.gradient.kind = read_enum(g, "kind", kGradient, w.gradient.kind);
  w.gradient.power_exponent = g.number("power_exponent", 0.0, 1.0, "", w.gradient.power_exponent);
  w.gradient.roughness_z0_m = g.number("roughness_z0_m", 1e-7, 1.0, "m", w.gradient.roughness_z0_m);
  const auto t = g.numbers("table", 0.0, 1000.0, "", 0, 400, std::vector<double>{});
  if (t.size() % 2 != 0) g.error_at("table", "expected (z_m, factor) pairs: an even count of numbers");
  for (size_t k = 0; k + 1 < t.size(); k += 2) w.gradient.table.emplace_back(t[k], t[k + 1]);
}

std::optional<double> optional_number(JsonReader& r, const std::string& key, double lo, double hi,
                                      const std::string& unit) {
  if (!r.has(key) || r.node().at(key).is_null()) {
    r.skip(key);
    return std::nullopt;
  }
  return r.number(key, lo, hi, unit);
}

void read_aero(JsonReader r, aero::Options& o) {
  o.layout = read_enum(r, "layout", kLayout, o.layout);
  o.mirror = r.boolean("mirror", o.mirror);
  o.wake_row_chords = r.number("wake_row_chords", 0.01, 5.0, "chords", o.wake_row_chords);
  o.time_step_s = optional_number(r, "time_step_s", 1e-6, 100.0, "s");
  o.freeze_wake_after_steps = r.integer("freeze_wake_after_steps", 0, 1000000, o.freeze_wake_after_steps);
  o.max_wake_rows = r.integer("max_wake_rows", 1, 100000, o.max_wake_rows);
  o.wake_standoff_fraction = r.number("wake_standoff_fraction", 0.0, 1.0, "", o.wake_standoff_fraction);
  o.core_model = read_enum(r, "core_model", kCore, o.core_model);
  o.bound_core_fraction = r.number("bound_core_fraction", 0.0, 1.0, "", o.bound_core_fraction);
  o.wake_core_fraction = r.number("wake_core_fraction", 0.0, 2.0, "", o.wake_core_fraction);
  o.linear_solver = read_enum(r, "linear_solver", kLinear, o.linear_solver);
  o.gmres_threshold_unknowns = r.integer("gmres_threshold_unknowns", 1, 10000000, o.gmres_threshold_unknowns);
  o.gmres_tolerance = r.number("gmres_tolerance", 1e-16, 1e-2, "", o.gmres_tolerance);
  o.gmres_max_iterations = r.integer("gmres_max_iterations", 1, 10000, o.gmres_max_iterations);
  o.threads = r.integer("threads", 0, 1024, o.threads);
  o.force_tolerance = r.number("force_tolerance", 1e-12, 0.5, "", o.force_tolerance);
  o.convergence_window = r.integer("convergence_window", 1, 1000, o.convergence_window);
  o.min_steps = r.integer("min_steps", 1, 100000, o.min_steps);
  o.divergence_speed_ratio = r.number("divergence_speed_ratio", 1.0, 1e6, "", o.divergence_speed_ratio);
  o.reference_area_m2 = optional_number(r, "reference_area_m2", 1e-6, 1e5, "m^2");
  o.reference_height_m = optional_number(r, "reference_height_m", 0.0, 1000.0, "m");
  o.reference_speed_mps = optional_number(r, "reference_speed_mps", 1e-3, 100.0, "m/s");
  o.air_density_kgm3 = r.number("air_density_kgm3", 0.5, 2.0, "kg/m^3", o.air_density_kgm3);
}

void read_coupling(JsonReader r, coupling::CouplingOptions& o) {
  o.relaxation_start_step = r.integer("relaxation_start_step", 1, 100000, o.relaxation_start_step);
  o.max_steps = r.integer("max_steps", 1, 100000, o.max_steps);
  o.damping = r.number("damping", 0.01, 1.0, "", o.damping);
  o.force_tolerance_rel = r.number("force_tolerance_rel", 1e-9, 0.5, "", o.force_tolerance_rel);
  o.shape_tolerance_rel = r.number("shape_tolerance_rel", 1e-9, 0.5, "", o.shape_tolerance_rel);
  o.convergence_window = r.integer("convergence_window", 1, 1000, o.convergence_window);
  o.structure_iterations = r.integer("structure_iterations", 1, 10000, o.structure_iterations);
}

void read_pressure(JsonReader r, coupling::PrescribedPressure& p) {
  p.tabulated = r.choice("kind", {"uniform", "table"}, "uniform") == "table";
  p.uniform_Pa = r.number("uniform_Pa", -1e6, 1e6, "Pa", 0.0);
  if (!p.tabulated) return;
  p.table_u = r.numbers("u", 0.0, 1.0, "", 1, 1000);
  p.table_v = r.numbers("v", 0.0, 1.0, "", 1, 1000);
  r.skip("pressure_Pa");
  const auto it = r.node().find("pressure_Pa");
  if (it == r.node().end() || !it->is_array()) {
    r.error_at("pressure_Pa", "expected an array of rows (one per v value) of pressures [Pa]");
    return;
  }
  for (size_t row = 0; row < it->size(); ++row) {
    std::vector<double> vals;
    for (const auto& x : (*it)[row]) vals.push_back(x.is_number() ? x.get<double>() : std::nan(""));
    p.table_Pa.push_back(vals);
  }
}

void read_outputs(JsonReader r, OutputRequest& o) {
  o.write_every = r.integer("write_every", 1, 100000, o.write_every);
  o.binary_vtp = r.choice("vtp_encoding", {"binary", "ascii"}, "binary") == "binary";
  o.include_mould = r.boolean("include_mould", o.include_mould);
  o.section_heights = r.numbers("section_heights", 0.0, 1.0, "", 0, 100, o.section_heights);
  o.stripe_heights = r.numbers("stripe_heights", 0.0, 1.0, "", 0, 100, o.stripe_heights);
  if (r.has("shape_formats")) {
    const auto& arr = r.node().at("shape_formats");
    r.skip("shape_formats");
    o.shape_formats.clear();
    for (size_t k = 0; arr.is_array() && k < arr.size(); ++k) {
      bool ok = false;
      for (const auto& [f, n] : kShapeFormat)
        if (arr[k].is_string() && arr[k].get<std::string>() == n) {
          o.shape_formats.push_back(f);
          ok = true;
        }
      if (!ok)
        r.error(r.child_path("shape_formats") + "[" + std::to_string(k) +
                "]: expected one of \"obj\", \"stl\", \"vtp\", \"step\", \"iges\"");
    }
  }
}

}  // namespace

void read_settings(JsonReader& root, Project& p) {
  read_trim(root.object("trim"), p.analysis);
  read_wind(root.object("wind"), p.analysis.wind);
  read_aero(root.object("aero"), p.analysis.aero);
  read_coupling(root.object("coupling"), p.analysis.coupling);
  read_pressure(root.object("pressure"), p.analysis.pressure);
  read_outputs(root.object("outputs"), p.outputs);
}

}  // namespace telltale::io::detail
