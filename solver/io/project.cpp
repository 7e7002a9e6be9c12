// SPDX-License-Identifier: GPL-3.0-or-later
#include "io/project.h"

#include "io/atomic_file.h"
#include "io/json_reader.h"
#include "io/project_read.h"

namespace telltale::io {
namespace {

std::string join(const std::string& source, const std::vector<std::string>& p) {
  std::string s = "cannot load project '" + source + "':";
  for (const auto& m : p) s += "\n  " + m;
  return s;
}

// Version 1 (the first draft of the format) named the apparent wind "beta_deg" /
// "speed_mps" and the relaxation start "coupling.relax_at_step".
void migrate_1_to_2(nlohmann::json& doc, std::vector<std::string>& warnings) {
  auto rename = [&](nlohmann::json& obj, const std::string& from, const std::string& to,
                    const std::string& where) {
    if (obj.is_object() && obj.contains(from)) {
      obj[to] = obj[from];
      obj.erase(from);
      warnings.push_back("migrated version 1 key '" + where + from + "' to '" + where + to + "'");
    }
  };
  if (doc.contains("wind")) {
    rename(doc["wind"], "beta_deg", "apparent_angle_deg", "wind.");
    rename(doc["wind"], "speed_mps", "apparent_speed_mps", "wind.");
  }
  if (doc.contains("coupling"))
    rename(doc["coupling"], "relax_at_step", "relaxation_start_step", "coupling.");
  doc["version"] = 2;
}

}  // namespace

std::string to_string(ShapeFormat f) {
  return detail::name_of(detail::kShapeFormat, f);
}

ProjectError::ProjectError(const std::string& source, std::vector<std::string> problems)
    : std::runtime_error(join(source, problems)), problems_(std::move(problems)) {}

void migrate_project_json(nlohmann::json& doc, const std::string& source,
                          std::vector<std::string>& warnings) {
  if (!doc.is_object()) throw ProjectError(source, {"the document must be a JSON object"});
  const auto f = doc.find("format");
  if (f == doc.end() || !f->is_string() || f->get<std::string>() != kProjectFormatName)
    throw ProjectError(source, {std::string("format: expected \"") + kProjectFormatName + "\", found " +
                                (f == doc.end() ? std::string("no \"format\" key") : f->dump())});
  const auto v = doc.find("version");
  if (v == doc.end() || !v->is_number_integer())
    throw ProjectError(source, {"version: expected an integer format version"});
  const int version = v->get<int>();
  if (version > kProjectFormatVersion)
    throw ProjectError(source, {"version = " + std::to_string(version) +
                                ": this file was written by a newer Telltale; "
                                "this build reads versions 1 to " +
                                std::to_string(kProjectFormatVersion) + ". Upgrade Telltale to open it."});
  if (version < 1)
    throw ProjectError(source,
                       {"version = " + std::to_string(version) + ", violated constraint: version >= 1"});
  if (version == 1) migrate_1_to_2(doc, warnings);
}

LoadedProject project_from_json_text(const std::string& text, const std::string& source) {
  nlohmann::json doc;
  try {
    doc = parse_json_text(text, source);
  } catch (const IoError& e) {
    throw ProjectError(source, {e.what()});
  }
  LoadedProject out;
  out.file_version = doc.is_object() && doc.contains("version") && doc["version"].is_number_integer()
                         ? doc["version"].get<int>()
                         : 0;
  migrate_project_json(doc, source, out.warnings);
  auto diag = std::make_shared<Diagnostics>();
  {
    JsonReader root(doc, "", diag);
    root.skip("format");
    root.skip("version");
    Project& p = out.project;
    p.analysis.name = root.text("name", "case");
    p.notes = root.text("notes", "");
    p.analysis.kind =
        detail::read_enum(root, "analysis", detail::kAnalysis, coupling::AnalysisKind::kCoupled);
    for (auto& s : root.objects("sails", 1, 8, true))
      p.analysis.sails.push_back(detail::read_sail(std::move(s)));
    detail::read_settings(root, p);
  }
  if (diag->errors.empty()) {
    const Validator v = out.project.analysis.validate();
    diag->errors.insert(diag->errors.end(), v.problems().begin(), v.problems().end());
  }
  if (!diag->errors.empty()) throw ProjectError(source, diag->errors);
  out.warnings.insert(out.warnings.end(), diag->warnings.begin(), diag->warnings.end());
  return out;
}

LoadedProject load_project(const std::filesystem::path& path) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const IoError& e) {
    throw ProjectError(path.string(), {e.what()});
  }
  return project_from_json_text(text, path.string());
}

void save_project(const std::filesystem::path& path, const Project& project) {
  write_file_atomic(path, project_to_json(project).dump(2) + "\n");
}

}  // namespace telltale::io
