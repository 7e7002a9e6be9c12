// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/run_output.h"

#include <algorithm>
#include <cstdio>
#include <functional>

#include "aero/options_table.h"
#include "geometry/stripes.h"
#include "io/atomic_file.h"
#include "io/cad_export.h"
#include "io/mesh_export.h"
#include "telltale/version.h"

namespace telltale::io {
namespace {

using ojson = nlohmann::ordered_json;

ojson vec(const Vec3& v) {
  return ojson::array({v.x(), v.y(), v.z()});
}

ojson loads_json(const aero::Loads& l) {
  ojson j = {{"force_gff_N", vec(l.force_gff_N)},
             {"moment_gff_Nm", vec(l.moment_gff_Nm)},
             {"thrust_N", l.thrust_N},
             {"side_force_N", l.side_force_N},
             {"lift_N", l.lift_N},
             {"drag_N", l.drag_N},
             {"heeling_moment_Nm", l.heeling_moment_Nm},
             {"yawing_moment_Nm", l.yawing_moment_Nm},
             {"CL", l.CL},
             {"CD", l.CD},
             {"induced_drag_trefftz_N", l.induced_drag_trefftz_N},
             {"CDi_trefftz", l.CDi_trefftz}};
  j["centre_of_effort_gff_m"] =
      l.centre_of_effort_gff_m.allFinite() ? vec(l.centre_of_effort_gff_m) : ojson(nullptr);
  return j;
}

ojson stripe_json(const geometry::StripeSection& s) {
  return {{"height_fraction", s.height_fraction},
          {"chord_m", s.chord_m},
          {"camber_percent", s.camber_percent},
          {"draft_percent", s.draft_percent},
          {"entry_angle_deg", s.entry_angle_deg},
          {"exit_angle_deg", s.exit_angle_deg},
          {"twist_deg", s.twist_deg},
          {"chord_angle_deg", s.chord_angle_deg}};
}

std::string step_name(int step, const std::string& part) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "step_%05d_%s.vtp", step, part.c_str());
  return buf;
}

}  // namespace

RunOutputWriter::RunOutputWriter(std::filesystem::path out_dir, OutputRequest request)
    : dir_(std::move(out_dir)), request_(std::move(request)), pvd_(dir_ / "series.pvd") {
  ensure_writable_directory(dir_);
  std::filesystem::create_directories(dir_ / "vtp");
  history_ = history_table({});
}

void RunOutputWriter::wrote(const std::string& file) {
  if (std::find(files_.begin(), files_.end(), file) == files_.end()) files_.push_back(file);
}

void RunOutputWriter::write_step_vtp(const coupling::Snapshot& snap) {
  const int step = snap.record.step;
  std::vector<std::string> files;
  for (const auto& [name, data] : snapshot_parts(snap)) {
    // The flow survey is taken every few steps: its file is named by the step it is of,
    // written once, and listed again at the later steps that show it.
    const bool flow = name == "flow" && snap.flow_survey;
    const std::string f = "vtp/" + step_name(flow ? snap.flow_survey->step : step, name);
    if (flow && snap.flow_survey->step == last_flow_step_) {
      files.push_back(f);
      continue;
    }
    if (flow) last_flow_step_ = snap.flow_survey->step;
    write_file_atomic(dir_ / f,
                      to_vtp(data, request_.binary_vtp ? VtpEncoding::kBase64Binary : VtpEncoding::kAscii),
                      Sync::kAtomic);  // one fsync per file; finish() syncs the directory
    files.push_back(f);
    wrote(f);
  }
  pvd_.add_step(step, files);  // after the .vtp files exist: the .pvd only lists complete files
  wrote("series.pvd");
  last_vtp_step_ = step;
}

void RunOutputWriter::on_step(const coupling::StepRecord& record, const coupling::Runner& runner) {
  // history.csv grows by one appended row per step (one fsync); finish() rewrites it whole.
  CsvTable row = history_table({record});
  const std::string text = to_csv(row);
  if (history_.rows.empty()) {
    history_.header = row.header;  // the viscous columns, when on
    write_file_atomic(dir_ / "history.csv", text, Sync::kAtomic);
  } else {
    append_file(dir_ / "history.csv", text.substr(text.find('\n') + 1));
  }
  history_.rows.push_back(std::move(row.rows.front()));
  wrote("history.csv");
  if (record.step % request_.write_every == 0) write_step_vtp(runner.snapshot());
}

void write_shape_file(const std::filesystem::path& p, const std::vector<NamedGrid>& grids, ShapeFormat f,
                      VtpEncoding vtp_encoding) {
  switch (f) {
    case ShapeFormat::kObj:
      write_obj(p, grids);
      break;
    case ShapeFormat::kStl:
      write_binary_stl(p, grids);
      break;
    case ShapeFormat::kVtp: {
      PolyData d;
      for (const auto& g : grids) d.append_grid(g.grid);
      write_vtp(p, d, vtp_encoding);
      break;
    }
    case ShapeFormat::kStep:
    case ShapeFormat::kIges:
      export_cad(p, grids, f == ShapeFormat::kStep ? CadFormat::kStep : CadFormat::kIges);
      write_cad_names(p.string() + ".names.json", grids, p.filename().string());
      break;
  }
}

ojson RunOutputWriter::finish(const coupling::RunSummary& summary, const coupling::Runner& runner,
                              const RunContext& context) {
  const coupling::Snapshot snap = runner.snapshot();
  // Every export is tried; a failure (a full disk while the IGES is written) is recorded and
  // summary.json is still written, with the failures in it, before the first is rethrown.
  ojson failures = ojson::array();
  const auto attempt = [&](const std::string& file, const std::function<void()>& write) {
    try {
      write();
      wrote(file);
      if (file.size() > 5 &&
          (file.substr(file.size() - 5) == ".step" || file.substr(file.size() - 5) == ".iges"))
        wrote(file + ".names.json");
    } catch (const std::exception& e) {
      failures.push_back({{"file", file}, {"error", e.what()}});
    }
  };
  if (snap.record.step > 0 && snap.record.step != last_vtp_step_)
    attempt("series.pvd", [&] { write_step_vtp(snap); });
  std::vector<NamedGrid> flying, mould;
  for (const auto& s : snap.sails) {
    flying.push_back({s.name, s.flying_aero});
    mould.push_back({s.name + "_mould", s.mould_aero});
  }
  for (const auto& [stem, grids] :
       {std::pair{std::string("flying_shape"), &flying}, std::pair{std::string("mould"), &mould}}) {
    if (stem == "mould" && !request_.include_mould) continue;
    for (ShapeFormat f : request_.shape_formats) {
      const std::string file = stem + "." + to_string(f);
      attempt(file, [&, grids = grids] {
        write_shape_file(dir_ / file, *grids, f,
                         request_.binary_vtp ? VtpEncoding::kBase64Binary : VtpEncoding::kAscii);
      });
    }
  }
  if (!request_.stripe_heights.empty())
    attempt("stripes.csv",
            [&] { write_csv(dir_ / "stripes.csv", stripes_table(snap, request_.stripe_heights)); });
  if (!request_.section_heights.empty())
    attempt("sections.csv",
            [&] { write_csv(dir_ / "sections.csv", sections_table(snap, request_.section_heights)); });
  attempt("history.csv", [&] { write_csv(dir_ / "history.csv", history_table(summary.history)); });
  if (has_bodies(snap)) attempt("bodies.csv", [&] { write_csv(dir_ / "bodies.csv", bodies_table(snap)); });
  if (!snap.boundary_layers.empty()) {
    attempt("boundary_layer_lines.csv",
            [&] { write_csv(dir_ / "boundary_layer_lines.csv", boundary_layer_lines_table(snap)); });
    attempt("boundary_layer.csv",
            [&] { write_csv(dir_ / "boundary_layer.csv", boundary_layer_table(snap)); });
  }
  ojson doc = summary_json(summary, runner, snap, request_, context);
  doc["export_failures"] = failures;
  write_file_atomic(dir_ / "summary.json", doc.dump(2) + "\n");
  wrote("summary.json");
  if (!failures.empty())
    throw IoError("writing " + failures[0]["file"].get<std::string>() +
                  " failed: " + failures[0]["error"].get<std::string>() + " (summary.json lists " +
                  std::to_string(failures.size()) + " failed file(s))");
  return doc;
}

ojson summary_json(const coupling::RunSummary& summary, const coupling::Runner& runner,
                   const coupling::Snapshot& snap, const OutputRequest& request, const RunContext& context) {
  const coupling::Case& c = runner.current_case();
  ojson doc = {{"format", "telltale-summary"},
               {"version", 1},
               {"telltale_version", kVersion},
               {"project", context.project_file},
               {"case", c.name},
               {"analysis", coupling::to_string(c.kind)},
               {"termination", to_string(summary.termination)},
               {"message", summary.message},
               {"steps", summary.steps},
               {"relaxation_start_step", summary.relaxation_start_step},
               {"converged_step", summary.converged_step},
               {"convergence_criteria", summary.convergence_criteria},
               {"diverged_step", summary.divergence.step},
               {"diverged_quantity", to_string(summary.divergence.quantity)},
               {"wall_time_s", context.wall_time_s},
               {"threads", context.threads},
               {"memory_estimate_bytes", context.memory_estimate_B}};
  doc["units"] = {{"force", "N (GFF: X downwind, Y starboard, Z up)"},
                  {"moment", "N m about the GFF origin"},
                  {"length", "m"},
                  {"angle", "deg"}};
  if (const aero::UnsteadySolver* a = runner.aero_solver())
    doc["reference"] = {{"area_m2", a->reference_area_m2()},
                        {"area_basis", a->reference_area_basis()},
                        {"speed_mps", a->reference_speed_mps()},
                        {"height_m", a->reference_height_m()},
                        {"time_step_s", a->time_step_s()}};
  if (const aero::UnsteadySolver* a = runner.aero_solver()) {  // which evaluator ran (docs/theory.md §3)
    const aero::WakeEvaluatorStats& w = a->wake_evaluator_totals();
    doc["wake_velocity"] = {
        {"option", opt::name_of(aero::kVelocityEvaluatorNames, a->options().velocity_evaluator)},
        {"evaluators", w.evaluators()},
        {"direct_evaluations", w.direct_evaluations},
        {"treecode_evaluations", w.tree_evaluations},
        {"treecode_max_sampled_error", w.tree_sampled_error}};
  }
  if (snap.flow_survey) {  // the newest off-body survey (aero/flow_survey.h), the series' "flow" part
    const aero::FlowSurvey& f = *snap.flow_survey;
    doc["flow_survey"] = {{"step", f.step},
                          {"lines", f.lines.size()},
                          {"slice_points", f.slice.points_gff_m.size()},
                          {"slice_height_m", f.slice.height_m},
                          {"points_evaluated", f.points_evaluated},
                          {"wall_time_s", f.wall_time_s}};
  }
  doc["final"] = loads_json(snap.record.total);
  doc["final"]["max_deflection_m"] = snap.record.max_deflection_m;
  doc["final"]["max_strain"] = snap.record.max_strain;
  if (snap.record.viscous) {  // the boundary layer's wall shear, included in the loads above
    doc["final"]["viscous_drag_N"] = snap.record.viscous_total.drag_N;
    doc["final"]["induced_drag_N"] = snap.record.total.drag_N - snap.record.viscous_total.drag_N;
    doc["final"]["viscous"] = loads_json(snap.record.viscous_total);
  }
  ojson sails = ojson::array();
  for (size_t k = 0; k < snap.sails.size(); ++k) {
    const auto& st = snap.sails[k];
    ojson s = {{"name", st.name}};
    if (k < snap.record.sails.size()) s["loads"] = loads_json(snap.record.sails[k]);
    double dmax = 0, emax = 0;
    for (double d : st.node_deflection_m) dmax = std::max(dmax, d);
    for (double e : st.node_strain) emax = std::max(emax, e);
    s["max_deflection_m"] = dmax;
    s["max_strain"] = emax;
    s["structure_termination"] = structure::to_string(st.structure.termination);
    if (k < snap.boundary_layers.size()) s["boundary_layer"] = boundary_layer_json(snap, k);
    ojson stripes = {{"mould", ojson::array()}, {"flying", ojson::array()}};
    for (const auto& x : geometry::analyse_stripes(st.mould_aero, request.stripe_heights))
      stripes["mould"].push_back(stripe_json(x));
    for (const auto& x : geometry::analyse_stripes(st.flying_aero, request.stripe_heights))
      stripes["flying"].push_back(stripe_json(x));
    s["stripes"] = stripes;
    sails.push_back(s);
  }
  doc["sails"] = sails;
  if (has_bodies(snap)) {  // pressure loads per body (docs/bodies.md), included in "final"
    ojson bodies = ojson::array();
    for (const aero::BodySnapshot& b : snap.aero->bodies) {
      bodies.push_back({{"name", b.name}, {"panels", b.cp.size()}, {"loads", loads_json(b.loads)}});
      if (b.separated) bodies.back()["separated"] = separated_region_json(*b.separated);
    }
    doc["bodies"] = bodies;
  }
  return doc;
}

}  // namespace telltale::io
