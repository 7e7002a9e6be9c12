// SPDX-License-Identifier: GPL-3.0-or-later
// The case folders of a sweep's output directory and their completion rule:
//
//   OUT/cases/case-00007/project.json   the case's generated project
//   OUT/cases/case-00007/log.txt        the run's stdout and stderr
//   OUT/cases/case-00007/summary.json   ... the run's files that the sweep keeps
//   OUT/cases/case-00007/done.json      the completion marker, renamed in LAST
//
// A case is complete exactly when done.json exists, parses and names this case with these
// inputs (so a case of an edited sweep whose values changed is redone). A folder without
// it is incomplete, whatever else it holds, and is emptied before the case runs again.
// The marker carries the case's status, reason and figures, so the gather reads markers
// only. docs/sweep-format.md, "Output directory".
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sweep/sweep_file.h"

namespace telltale::sweep {

inline constexpr const char* kMarkerName = "done.json";

/// What became of a case.
enum class CaseStatus {
  kConverged,   ///< the run converged (telltale-cli run exit 0)
  kStepLimit,   ///< ran to its step limit without converging (exit 3); files complete
  kFailed,      ///< the run failed, the project was refused, or it crashed (signal)
  kIncomplete,  ///< no completion marker: never run, running, or interrupted
};
std::string to_string(CaseStatus s);  ///< "converged", "step_limit", "failed", "incomplete"

/// "case-00007" (five digits at least, more when the sweep has more cases).
std::string case_name(size_t index, size_t case_count);
std::filesystem::path case_dir(const std::filesystem::path& out_dir, size_t index, size_t case_count);

/// The marker's content, read back.
struct CaseRecord {
  size_t index = 0;
  CaseStatus status = CaseStatus::kIncomplete;
  std::vector<double> inputs;      ///< one per axis
  nlohmann::ordered_json figures;  ///< path -> number, text or null
  std::string reason;              ///< failures: why; step limit: the run's message
  int exit_status = 0;             ///< telltale-cli run's exit status (128 + signal)
  double wall_time_s = 0.0;
  std::string started;  ///< when this run of the case started (UTC, ISO 8601)
};

/// The marker of case `index` if the case is complete with these inputs, else nullopt.
std::optional<CaseRecord> read_complete(const SweepSpec& spec, const std::filesystem::path& out_dir,
                                        size_t index);

/// Empties (creates) the case folder and writes its project.json. Returns the folder.
std::filesystem::path prepare_case(const SweepSpec& spec, const std::filesystem::path& out_dir, size_t index);

/// After the run of case `index` ended with `exit_status` (128 + signal if killed): the
/// figures from summary.json, the reason from the log, the files not kept removed, and the
/// marker written atomically, last. Returns the record written.
CaseRecord finish_case(const SweepSpec& spec, const std::filesystem::path& out_dir, size_t index,
                       int exit_status, double wall_time_s, const std::string& started);

/// Whether a run that ended with `exit_status` is an outcome of the case (a marker is
/// written) or an interruption (SIGINT, SIGTERM, SIGKILL, SIGHUP: no marker, the case
/// stays incomplete and a rerun redoes it).
bool is_outcome(int exit_status);

/// The gathered table: one row per case of the sweep, in case order.
struct Table {
  std::vector<CaseRecord> rows;
  size_t complete = 0, failed = 0, incomplete = 0;
};
Table gather(const SweepSpec& spec, const std::filesystem::path& out_dir);
/// OUT/sweep.csv and OUT/sweep.json (atomically). CSV columns: case, status, one per axis,
/// one per figure, reason; numbers as exact_number.
void write_table(const SweepSpec& spec, const std::filesystem::path& out_dir, const Table& table);
std::string table_csv(const SweepSpec& spec, const Table& table);
nlohmann::ordered_json table_json(const SweepSpec& spec, const Table& table);

}  // namespace telltale::sweep
