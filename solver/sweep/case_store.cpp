// SPDX-License-Identifier: GPL-3.0-or-later
#include "sweep/case_store.h"

#include <csignal>
#include <cstdio>
#include <sstream>

#include "io/atomic_file.h"
#include "io/csv_writer.h"
#include "io/json_reader.h"

namespace telltale::sweep {
namespace {

namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;

constexpr const char* kMarkerFormat = "telltale-sweep-case";
constexpr int kMarkerVersion = 1;

// The files a case folder always keeps besides the run's kept files.
bool always_kept(const std::string& name) {
  return name == "project.json" || name == "log.txt" || name == kMarkerName;
}

std::optional<CaseStatus> status_of(const std::string& s) {
  for (CaseStatus c : {CaseStatus::kConverged, CaseStatus::kStepLimit, CaseStatus::kFailed})
    if (to_string(c) == s) return c;
  return std::nullopt;
}

// The last non-empty line of the run's log: telltale-cli prints the reason of a refusal or
// a failure there ("telltale-cli: ...").
std::string last_line(const fs::path& log) {
  std::string text;
  try {
    text = io::read_file(log);
  } catch (const io::IoError&) {
    return "";
  }
  std::istringstream in(text);
  std::string line, last;
  while (std::getline(in, line)) {
    if (const auto cr = line.rfind('\r'); cr != std::string::npos) line = line.substr(cr + 1);
    if (line.find_first_not_of(" \t") != std::string::npos) last = line;
  }
  return last;
}

std::string signal_name(int sig) {
  switch (sig) {
    case SIGSEGV:
      return "SIGSEGV";
    case SIGABRT:
      return "SIGABRT";
    case SIGBUS:
      return "SIGBUS";
    case SIGFPE:
      return "SIGFPE";
    case SIGILL:
      return "SIGILL";
    default:
      return "signal " + std::to_string(sig);
  }
}

ojson record_json(const SweepSpec& spec, const CaseRecord& r) {
  ojson inputs = ojson::object();
  for (size_t a = 0; a < spec.axes.size() && a < r.inputs.size(); ++a)
    inputs[spec.axes[a].path] = r.inputs[a];
  return {{"case", r.index},
          {"status", to_string(r.status)},
          {"inputs", inputs},
          {"figures", r.figures},
          {"reason", r.reason},
          {"exit_status", r.exit_status},
          {"wall_time_s", r.wall_time_s},
          {"started", r.started}};
}

std::string cell(const ojson& v) {
  if (v.is_number()) return exact_number(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  return "";
}

}  // namespace

std::string to_string(CaseStatus s) {
  switch (s) {
    case CaseStatus::kConverged:
      return "converged";
    case CaseStatus::kStepLimit:
      return "step_limit";
    case CaseStatus::kFailed:
      return "failed";
    case CaseStatus::kIncomplete:
      break;
  }
  return "incomplete";
}

std::string case_name(size_t index, size_t case_count) {
  int width = 5;
  for (size_t n = case_count; n >= 100000; n /= 10) ++width;
  char buf[48];
  std::snprintf(buf, sizeof buf, "case-%0*zu", width, index);
  return buf;
}

fs::path case_dir(const fs::path& out_dir, size_t index, size_t case_count) {
  return out_dir / "cases" / case_name(index, case_count);
}

bool is_outcome(int exit_status) {
  if (exit_status == 130) return false;  // telltale-cli run cancelled by SIGINT
  if (exit_status > 128) {
    const int sig = exit_status - 128;
    return !(sig == SIGINT || sig == SIGTERM || sig == SIGKILL || sig == SIGHUP);
  }
  return true;
}

std::optional<CaseRecord> read_complete(const SweepSpec& spec, const fs::path& out_dir, size_t index) {
  const fs::path marker = case_dir(out_dir, index, spec.case_count()) / kMarkerName;
  std::error_code ec;
  if (!fs::exists(marker, ec)) return std::nullopt;
  nlohmann::json m;
  try {
    m = io::parse_json_text(io::read_file(marker), marker.string());
  } catch (const io::IoError&) {
    return std::nullopt;  // unreadable: the case is redone
  }
  if (!m.is_object() || m.value("format", "") != kMarkerFormat || m.value("version", 0) != kMarkerVersion ||
      !m.contains("case") || !m["case"].is_number_unsigned() || m["case"].get<size_t>() != index)
    return std::nullopt;
  CaseRecord r;
  r.index = index;
  const auto st = status_of(m.value("status", ""));
  if (!st) return std::nullopt;
  r.status = *st;
  // The inputs must be this case's: a marker left by an edited sweep does not count.
  const std::vector<double> want = spec.case_values(index);
  const auto& in = m.contains("inputs") ? m["inputs"] : nlohmann::json();
  if (!in.is_object() || in.size() != want.size()) return std::nullopt;
  for (size_t a = 0; a < want.size(); ++a) {
    const auto it = in.find(spec.axes[a].path);
    if (it == in.end() || !it->is_number() || it->get<double>() != want[a]) return std::nullopt;
  }
  r.inputs = want;
  r.figures = m.contains("figures") ? ojson::parse(m["figures"].dump()) : ojson::object();
  r.reason = m.value("reason", "");
  r.exit_status = m.value("exit_status", 0);
  r.wall_time_s = m.value("wall_time_s", 0.0);
  r.started = m.value("started", "");
  return r;
}

fs::path prepare_case(const SweepSpec& spec, const fs::path& out_dir, size_t index) {
  const fs::path dir = case_dir(out_dir, index, spec.case_count());
  std::error_code ec;
  fs::remove_all(dir, ec);  // an incomplete folder: whatever an interrupted run left
  if (ec) throw io::IoError("cannot empty the case folder '" + dir.string() + "': " + ec.message());
  fs::create_directories(dir);
  io::write_file_atomic(dir / "project.json", spec.case_project(index).dump(2) + "\n");
  return dir;
}

CaseRecord finish_case(const SweepSpec& spec, const fs::path& out_dir, size_t index, int exit_status,
                       double wall_time_s, const std::string& started) {
  const fs::path dir = case_dir(out_dir, index, spec.case_count());
  CaseRecord r;
  r.index = index;
  r.inputs = spec.case_values(index);
  r.exit_status = exit_status;
  r.wall_time_s = wall_time_s;
  r.started = started;
  r.figures = ojson::object();
  ojson summary;
  bool have_summary = false;
  try {
    summary = ojson::parse(io::read_file(dir / "summary.json"));
    have_summary = true;
  } catch (const std::exception&) {
  }
  std::vector<std::string> missing;
  for (const auto& f : spec.figures) {
    const ojson* v = have_summary ? find_json_path(summary, f) : nullptr;
    r.figures[f] = v ? *v : ojson(nullptr);
    if (!v && have_summary) missing.push_back(f);
  }
  if (exit_status == 0) {
    r.status = CaseStatus::kConverged;
  } else if (exit_status == 3) {
    r.status = CaseStatus::kStepLimit;
    r.reason = have_summary ? summary.value("message", "") : "";
  } else {
    r.status = CaseStatus::kFailed;
    if (exit_status > 128)
      r.reason = "the run crashed (" + signal_name(exit_status - 128) + ")";
    else if (exit_status == 127)
      r.reason = "telltale-cli could not be started";
    else
      r.reason = last_line(dir / "log.txt");
    if (r.reason.empty()) r.reason = "exit status " + std::to_string(exit_status);
  }
  if (!missing.empty() && r.status != CaseStatus::kFailed) {
    std::string s = "not in summary.json:";
    for (const auto& m : missing) s += " " + m;
    r.reason = r.reason.empty() ? s : r.reason + "; " + s;
  }
  // Only the kept files stay; the marker goes in last, so a kill before this line leaves
  // an incomplete folder, never a complete-looking one with files missing.
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (always_kept(name)) continue;
    bool keep = false;
    for (const auto& f : spec.files) keep = keep || f == "*" || f == name;
    if (!keep) fs::remove_all(e.path(), ec);
  }
  ojson m = {{"format", kMarkerFormat}, {"version", kMarkerVersion}};
  const ojson rec = record_json(spec, r);
  for (const auto& [k, v] : rec.items()) m[k] = v;
  io::write_file_atomic(dir / kMarkerName, m.dump(2) + "\n");
  return r;
}

Table gather(const SweepSpec& spec, const fs::path& out_dir) {
  Table t;
  const size_t n = spec.case_count();
  t.rows.reserve(n);
  for (size_t k = 0; k < n; ++k) {
    if (auto done = read_complete(spec, out_dir, k)) {
      ++t.complete;
      if (done->status == CaseStatus::kFailed) ++t.failed;
      t.rows.push_back(std::move(*done));
    } else {
      CaseRecord r;
      r.index = k;
      r.inputs = spec.case_values(k);
      r.figures = ojson::object();
      for (const auto& f : spec.figures) r.figures[f] = nullptr;
      r.reason = "no completion marker (not run, or interrupted)";
      ++t.incomplete;
      t.rows.push_back(std::move(r));
    }
  }
  return t;
}

std::string table_csv(const SweepSpec& spec, const Table& table) {
  io::CsvTable csv;
  csv.header = {"case", "status"};
  for (const auto& a : spec.axes) csv.header.push_back(a.path);
  for (const auto& f : spec.figures) csv.header.push_back(f);
  csv.header.push_back("reason");
  for (const auto& r : table.rows) {
    std::vector<io::CsvCell> row{static_cast<long long>(r.index), to_string(r.status)};
    for (double x : r.inputs) row.emplace_back(exact_number(x));
    for (const auto& f : spec.figures) row.emplace_back(r.figures.contains(f) ? cell(r.figures[f]) : "");
    row.emplace_back(r.reason);
    csv.rows.push_back(std::move(row));
  }
  return io::to_csv(csv);
}

ojson table_json(const SweepSpec& spec, const Table& table) {
  ojson axes = ojson::array(), figures = ojson::array(), cases = ojson::array();
  for (const auto& a : spec.axes) axes.push_back(a.path);
  for (const auto& f : spec.figures) figures.push_back(f);
  for (const auto& r : table.rows) {
    ojson j = record_json(spec, r);
    j.erase("wall_time_s");  // the table holds what the case computed, not how long it took
    j.erase("started");
    cases.push_back(j);
  }
  return {{"format", "telltale-sweep-table"},
          {"version", 1},
          {"sweep", spec.file.string()},
          {"project", spec.project_file.string()},
          {"axes", axes},
          {"figures", figures},
          {"counts",
           {{"cases", table.rows.size()},
            {"complete", table.complete},
            {"failed", table.failed},
            {"incomplete", table.incomplete}}},
          {"cases", cases}};
}

void write_table(const SweepSpec& spec, const fs::path& out_dir, const Table& table) {
  io::write_file_atomic(out_dir / "sweep.csv", table_csv(spec, table));
  io::write_file_atomic(out_dir / "sweep.json", table_json(spec, table).dump(2) + "\n");
}

}  // namespace telltale::sweep
