// SPDX-License-Identifier: GPL-3.0-or-later
// Everything a run writes into its output directory: history.csv, the ParaView
// series (.pvd + one .vtp per written step), summary.json, the flying shape of each sail
// (OBJ / STL / VTP / STEP / IGES), stripes.csv and sections.csv. Every file is written
// atomically, so an interrupted run leaves complete files only.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "coupling/runner.h"
#include "io/csv_writer.h"
#include "io/mesh_export.h"
#include "io/project.h"
#include "io/vtp_writer.h"

namespace telltale::io {

/// Run facts the solver does not know (front-end side).
struct RunContext {
  std::string project_file;
  double wall_time_s = 0.0;
  int threads = 0;
  double memory_estimate_B = 0.0;  ///< coupling::estimate_memory (0: not estimated)
};

class RunOutputWriter {
 public:
  /// Checks that `out_dir` is writable (creating it); throws IoError before any run starts.
  RunOutputWriter(std::filesystem::path out_dir, OutputRequest request);

  /// After each step: appends the history row (history.csv rewritten atomically) and,
  /// every `write_every` steps, a .vtp of the snapshot added to the .pvd.
  void on_step(const coupling::StepRecord& record, const coupling::Runner& runner);
  /// At the end (also after a cancel or a failure): last .vtp, shapes, stripes, sections,
  /// summary.json. Returns the summary document.
  nlohmann::ordered_json finish(const coupling::RunSummary& summary, const coupling::Runner& runner,
                                const RunContext& context);

  const std::filesystem::path& directory() const { return dir_; }
  /// Every file this writer wrote (relative to the directory), for the folder's manifest.
  const std::vector<std::string>& files() const { return files_; }

 private:
  void write_step_vtp(const coupling::Snapshot& snap);
  std::filesystem::path dir_;
  OutputRequest request_;
  CsvTable history_;
  PvdSeries pvd_;
  int last_vtp_step_ = -1;
  int last_flow_step_ = -1;  ///< the flow survey's step whose file is written
  std::vector<std::string> files_;
  void wrote(const std::string& file);
};

/// One shape file of `format` at `path` (OBJ, binary STL, VTP, STEP, IGES); STEP and IGES
/// also get the `<path>.names.json` side file of edge and corner names.
void write_shape_file(const std::filesystem::path& path, const std::vector<NamedGrid>& grids,
                      ShapeFormat format, VtpEncoding vtp_encoding = VtpEncoding::kBase64Binary);

/// The flying sails of a snapshot: aero panels with cp_windward, cp_leeward, delta_cp (cells)
/// and deflection_m (points).
PolyData snapshot_polydata(const coupling::Snapshot& snap);
/// All parts of one written step, each its own .vtp (ParaView shows them as one dataset):
/// "sails" (as above), "membrane" (structures nodes: delta_cp, pressure_Pa, deflection_m,
/// strain, tension_N, displacement_m), "wakes" (quads, ring_strength_m2ps) and "cords"
/// (lines: tension_N, strain, kind 0 u / 1 v / 2 diag+ / 3 diag-), and "bodies" when the
/// case has a mast or hull (bodies_piece below).
std::vector<std::pair<std::string, PolyData>> snapshot_parts(const coupling::Snapshot& snap);
/// The "flow" part of snapshot_parts: the survey's streamlines, then its slice (the GUI writes
/// it with the slice plane the designer moved, aero::cut_slice, in place of the survey's own).
PolyData flow_polydata(const aero::FlowSurvey& survey);

/// The bodies (io/run_bodies.cpp, docs/bodies.md), when the step has any: the "bodies"
/// part (the panels with cp, source_mps, doublet_m2ps, velocity_mps, body_index per cell)
/// and bodies.csv (one row per panel: centroid, normal, area, source, doublet, velocity,
/// Cp, pressure force).
bool has_bodies(const coupling::Snapshot& snap);
void bodies_piece(const coupling::Snapshot& snap, PolyData& data);
CsvTable bodies_table(const coupling::Snapshot& snap);
/// The body's separated region (the mast's lee bubble) for summary.json's "bodies" entry:
/// model, criterion, separation angles, height range, pressure, flatness, net outflow.
nlohmann::ordered_json separated_region_json(const bodies::SeparatedRegion& region);

/// history.csv header and one row per StepRecord.
CsvTable history_table(const std::vector<coupling::StepRecord>& history);

/// stripes.csv (mould and flying shape) and sections.csv rows.
CsvTable stripes_table(const coupling::Snapshot& snap, const std::vector<double>& heights);
CsvTable sections_table(const coupling::Snapshot& snap, const std::vector<double>& heights);

/// With the boundary layer on (io/run_boundary_layer.cpp): boundary_layer_lines.csv (the
/// transition and separation point of each streamline), boundary_layer.csv (every station
/// of every streamline) and the "boundary_layer" object of sail k in summary.json (null
/// when the viscous stage did not run).
CsvTable boundary_layer_lines_table(const coupling::Snapshot& snap);
CsvTable boundary_layer_table(const coupling::Snapshot& snap);
nlohmann::ordered_json boundary_layer_json(const coupling::Snapshot& snap, std::size_t sail);

/// summary.json as a document (termination, steps, relaxation start, forces in the GFF with
/// units, coefficients, per-sail results, stripes, wall time, threads).
nlohmann::ordered_json summary_json(const coupling::RunSummary& summary, const coupling::Runner& runner,
                                    const coupling::Snapshot& snap, const OutputRequest& request,
                                    const RunContext& context);

}  // namespace telltale::io
