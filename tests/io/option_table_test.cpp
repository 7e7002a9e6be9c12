// SPDX-License-Identifier: GPL-3.0-or-later
// The field tables (core/option_table.h) are the one vocabulary of the project file:
// every field round-trips, validate() and the loader agree at and beyond every limit,
// and docs/project-format.md shows the tables as they are.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "aero/options_table.h"
#include "bodies/options_table.h"
#include "boundary_layer/options_table.h"
#include "coupling/case_table.h"
#include "geometry/sail_table.h"
#include "io/atomic_file.h"
#include "io/project.h"
#include "io/project_fields.h"
#include "structure/membrane_table.h"
#include "wind/wind_table.h"

namespace telltale::io {
namespace {

// The optional mast and hull sections: present (default values) once a probe touches them.
bodies::MastSpec& mast_ref(Project& p) {
  if (!p.analysis.mast) p.analysis.mast.emplace();
  return *p.analysis.mast;
}
const bodies::MastSpec& mast_ref(const Project& p) {
  static const bodies::MastSpec none{};  // a project without the section: the defaults
  return p.analysis.mast ? *p.analysis.mast : none;
}
bodies::HullSpec& hull_ref(Project& p) {
  if (!p.analysis.hull) p.analysis.hull.emplace();
  return *p.analysis.hull;
}
const bodies::HullSpec& hull_ref(const Project& p) {
  static const bodies::HullSpec none{};
  return p.analysis.hull ? *p.analysis.hull : none;
}
const auto mast_of = [](auto& p) -> auto& {
  return mast_ref(p);
};
const auto hull_of = [](auto& p) -> auto& {
  return hull_ref(p);
};

std::filesystem::path source(const std::string& rel) {
  return std::filesystem::path(TELLTALE_SOURCE_DIR) / rel;
}

// Paper Test 2 (validation A3) with one trim, fibre layout and batten, so that every
// table has an instance in the project.
Project base_project() {
  Project p = load_project(source("resources/examples/test2-trapezoid.json")).project;
  auto& s = p.analysis.sails.at(0);
  s.fibre_layouts.push_back({});
  s.battens.push_back({});
  p.analysis.trims.resize(p.analysis.sails.size());
  return p;
}

// A value of `f` other than its current one that the field's range allows: a step of
// 1e-3 of the range (1 for integers) away from the current value, inward at a limit.
// Small, so that the rules between fields (luff angle, roach, ...) still hold.
template <typename S>
void perturb(const opt::Field<S>& f, S& s) {
  const auto step = [&](double x) {
    const double d = f.is_integral() ? 1.0 : 1e-3 * (f.hi - f.lo);
    return x + d <= f.hi ? x + d : x - d;
  };
  switch (f.type) {
    case opt::Type::kBoolean:
      f.set(s, f.get(s).value_or(0.0) != 0.0 ? 0.0 : 1.0);
      return;
    case opt::Type::kEnum:
      f.set(s, std::fmod(f.get(s).value_or(0.0) + 1.0, static_cast<double>(f.choices.size())));
      return;
    case opt::Type::kOptionalNumber:
      f.set(s, f.get(s) ? step(*f.get(s)) : 0.5 * (f.lo + f.hi));
      return;
    case opt::Type::kVec3: {
      Vec3 v = f.get_vec(s);
      for (int k = 0; k < 3; ++k) v[k] = step(v[k]);
      f.set_vec(s, v);
      return;
    }
    default:
      f.set(s, step(*f.get(s)));
  }
}

template <typename S>
bool same(const opt::Field<S>& f, const S& a, const S& b) {
  return f.type == opt::Type::kVec3 ? f.get_vec(a) == f.get_vec(b) : f.get(a) == f.get(b);
}

/// One table and where its struct is in a project.
struct TableCase {
  std::string name;
  std::function<void(const std::function<void(const std::string& key, std::function<void(Project&)> change,
                                              std::function<bool(const Project&, const Project&)> equal)>&)>
      each_change;
};

template <typename S, typename Ref>
TableCase table_case(std::string name, const opt::Table<S>& table, Ref ref) {
  return {name, [&table, ref](const auto& visit) {
            for (const auto& f : table) {
              const auto* e = &f;
              visit(
                  f.key, [e, ref](Project& p) { perturb(*e, ref(p)); },
                  [e, ref](const Project& a, const Project& b) { return same(*e, ref(a), ref(b)); });
            }
          }};
}

std::vector<TableCase> all_tables() {
  auto sail = [](auto& p) -> auto& {
    return p.analysis.sails.at(0);
  };
  return {
      table_case(
          "case", coupling::case_table(), [](auto& p) -> auto& { return p.analysis; }),
      table_case(
          "plan", geometry::sail_plan_table(), [sail](auto& p) -> auto& { return sail(p).plan; }),
      table_case(
          "station",
          geometry::mould_station_table(), [sail](auto& p) -> auto& { return sail(p).plan.stations.at(0); }),
      table_case("grids", coupling::sail_grids_table(), sail),
      table_case(
          "material",
          structure::material_table(), [sail](auto& p) -> auto& { return sail(p).membrane.material; }),
      table_case(
          "membrane", structure::membrane_table(), [sail](auto& p) -> auto& { return sail(p).membrane; }),
      table_case(
          "fibre_layout",
          coupling::fibre_layout_table(), [sail](auto& p) -> auto& { return sail(p).fibre_layouts.at(0); }),
      table_case(
          "batten", coupling::batten_table(), [sail](auto& p) -> auto& { return sail(p).battens.at(0); }),
      table_case(
          "attitude", geometry::rig_attitude_table(), [](auto& p) -> auto& { return p.analysis.attitude; }),
      table_case(
          "trim", coupling::sail_trim_table(), [](auto& p) -> auto& { return p.analysis.trims.at(0); }),
      table_case(
          "wind", wind::wind_table(), [](auto& p) -> auto& { return p.analysis.wind; }),
      table_case(
          "gradient", wind::gradient_table(), [](auto& p) -> auto& { return p.analysis.wind.gradient; }),
      table_case(
          "aero", aero::options_table(), [](auto& p) -> auto& { return p.analysis.aero; }),
      table_case(
          "coupling", coupling::coupling_table(), [](auto& p) -> auto& { return p.analysis.coupling; }),
      table_case(
          "outputs", output_table(), [](auto& p) -> auto& { return p.outputs; }),
      table_case("mast", bodies::mast_table(), mast_of),
      table_case("hull", bodies::hull_table(), hull_of),
      table_case(
          "boundary_layer", boundary_layer::sail_options_table(),
          [](auto& p) -> auto& { return p.analysis.boundary_layer; }),
  };
}

LoadedProject reload(const Project& p) {
  return project_from_json_text(project_to_json(p).dump(2), "reload");
}

// Requirement: every field of every table is written and read. Two aero options
// (convection_core_fraction, wake_core_growth_per_chord) once were neither.
TEST(OptionTables, EveryFieldRoundTripsWithANonDefaultValue) {
  const Project base = base_project();
  for (const auto& t : all_tables())
    t.each_change([&](const std::string& key, auto change, auto equal) {
      Project p = base;
      change(p);
      ASSERT_FALSE(equal(p, base)) << t.name << "." << key << ": the perturbation changed nothing";
      ASSERT_TRUE(validate_project(p).ok()) << t.name << "." << key << ": " << validate_project(p).message();
      const LoadedProject q = reload(p);
      EXPECT_TRUE(equal(q.project, p)) << t.name << "." << key << " did not round-trip";
      EXPECT_TRUE(q.warnings.empty()) << t.name << "." << key << ": " << q.warnings.front();
    });
}

// Requirement: what validate() accepts, the loader accepts, and the reverse. The sheeting
// angle once was -60 .. 60 deg in the reader but -45 .. 90 deg in validate(): 70 deg was
// accepted by the GUI, saved, and refused on reopening.
TEST(OptionTables, ValidateAndLoadAgreeAtAndBeyondEveryLimit) {
  const Project base = base_project();
  int checked = 0;
  const auto probe = [&](const std::string& what, const Project& p) {
    const bool valid = validate_project(p).ok();
    bool loads = true;
    std::string why;
    try {
      reload(p);
    } catch (const ProjectError& e) {
      loads = false;
      why = e.what();
    }
    EXPECT_EQ(valid, loads) << what << ": validate " << (valid ? "accepts" : "refuses") << ", load "
                            << (loads ? "accepts" : "refuses") << " " << why << validate_project(p).message();
    ++checked;
  };
  // The limits of each numeric field: lo, hi, and 1% of the range beyond each.
  const auto limits = [&](const auto& table, auto ref, const std::string& name) {
    for (const auto& f : table) {
      if (f.type == opt::Type::kBoolean || f.type == opt::Type::kEnum) continue;
      const double margin = f.is_integral() ? 1.0 : 0.01 * (f.hi - f.lo);
      for (double x : {f.lo, f.hi, f.lo - margin, f.hi + margin}) {
        Project p = base;
        if (f.type == opt::Type::kVec3) {
          Vec3 v = f.get_vec(ref(p));
          v.x() = x;
          f.set_vec(ref(p), v);
        } else {
          f.set(ref(p), x);
        }
        probe(name + "." + f.key + " = " + doc_number(x), p);
      }
    }
  };
  auto sail = [](auto& p) -> auto& {
    return p.analysis.sails.at(0);
  };
  limits(
      geometry::sail_plan_table(), [sail](auto& p) -> auto& { return sail(p).plan; }, "plan");
  limits(
      geometry::mould_station_table(), [sail](auto& p) -> auto& { return sail(p).plan.stations.at(0); },
      "station");
  limits(coupling::sail_grids_table(), sail, "grids");
  limits(
      structure::material_table(), [sail](auto& p) -> auto& { return sail(p).membrane.material; },
      "material");
  limits(
      structure::membrane_table(), [sail](auto& p) -> auto& { return sail(p).membrane; }, "membrane");
  limits(
      coupling::fibre_layout_table(), [sail](auto& p) -> auto& { return sail(p).fibre_layouts.at(0); },
      "layout");
  limits(
      coupling::batten_table(), [sail](auto& p) -> auto& { return sail(p).battens.at(0); }, "batten");
  limits(
      geometry::rig_attitude_table(), [](auto& p) -> auto& { return p.analysis.attitude; }, "trim");
  limits(
      coupling::sail_trim_table(), [](auto& p) -> auto& { return p.analysis.trims.at(0); }, "trim.sails");
  limits(
      wind::wind_table(), [](auto& p) -> auto& { return p.analysis.wind; }, "wind");
  limits(
      wind::gradient_table(), [](auto& p) -> auto& { return p.analysis.wind.gradient; }, "gradient");
  limits(
      aero::options_table(), [](auto& p) -> auto& { return p.analysis.aero; }, "aero");
  limits(
      coupling::coupling_table(), [](auto& p) -> auto& { return p.analysis.coupling; }, "coupling");
  limits(
      output_table(), [](auto& p) -> auto& { return p.outputs; }, "outputs");
  limits(bodies::mast_table(), mast_of, "mast");
  limits(bodies::hull_table(), hull_of, "hull");
  limits(
      boundary_layer::sail_options_table(), [](auto& p) -> auto& { return p.analysis.boundary_layer; },
      "boundary_layer");
  EXPECT_GE(checked, 4 * 70);  // 72 numeric fields x 4 values: the probes ran
}

TEST(OptionTables, ASheetingAngleOf70DegIsRefusedByValidateAndByTheLoader) {
  Project p = base_project();
  p.analysis.sails[0].plan.sheeting_angle_deg = 70.0;
  const Validator v = p.analysis.validate();
  ASSERT_FALSE(v.ok());
  EXPECT_NE(v.message().find("sails[0].plan.sheeting_angle_deg = 70 deg, violated constraint: -45 deg <= "
                             "sails[0].plan.sheeting_angle_deg <= 60 deg"),
            std::string::npos)
      << v.message();
  EXPECT_THROW(reload(p), ProjectError);
}

// docs/project-format.md: each table's rows, as markdown_rows() writes them, in the
// section of the document about that table, once each.
std::string section_of(const std::string& doc, const std::string& heading) {
  std::istringstream in(doc);
  std::string line, out;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') {
      if (inside) break;
      inside = line.find(heading) != std::string::npos;
      continue;
    }
    if (inside) out += line + "\n";
  }
  return out;
}

void expect_rows_in(const std::string& doc, const std::string& heading, const std::string& rows) {
  const std::string sec = section_of(doc, heading);
  ASSERT_FALSE(sec.empty()) << "no section '" << heading << "' in docs/project-format.md";
  std::istringstream want(rows);
  std::string row;
  while (std::getline(want, row)) {
    const std::string key = row.substr(0, row.find("` |") + 3);  // "| `key` |"
    int count = 0;
    std::istringstream have(sec);
    std::string line;
    bool found = false;
    while (std::getline(have, line)) {
      if (line.rfind(key, 0) != 0) continue;
      ++count;
      found = found || line == row;
    }
    EXPECT_TRUE(found && count == 1) << "docs/project-format.md, section '" << heading
                                     << "': expected the row\n"
                                     << row << "\n(" << count << " rows for " << key
                                     << ")\nthe table's rows:\n"
                                     << rows;
  }
}

// Requirement: the docs tables are the option tables (wake_row_chords once was 0.25 in
// the docs but 1.0 in code).
TEST(OptionTables, TheDocsTablesAreTheOptionTables) {
  const std::string doc = read_file(source("docs/project-format.md"));
  expect_rows_in(doc, "## Top level", markdown_rows(coupling::case_table()));
  expect_rows_in(doc, "### `sails[k].plan`", markdown_rows(geometry::sail_plan_table()));
  expect_rows_in(doc, "#### `sails[k].plan.stations[m]`", markdown_rows(geometry::mould_station_table()));
  expect_rows_in(doc, "#### `sails[k].plan.leech_offsets[m]`", markdown_rows(geometry::leech_offset_table()));
  expect_rows_in(doc, "### `sails[k].grids`", markdown_rows(coupling::sail_grids_table()));
  expect_rows_in(
      doc, "### `sails[k].structure`",
      markdown_rows(structure::material_table(), "material.") + markdown_rows(structure::membrane_table()));
  expect_rows_in(doc, "#### `sails[k].structure.fibre_layouts[l]`",
                 markdown_rows(coupling::fibre_layout_table()));
  expect_rows_in(doc, "#### `sails[k].structure.battens[b]`", markdown_rows(coupling::batten_table()));
  expect_rows_in(doc, "## `trim`", markdown_rows(geometry::rig_attitude_table()));
  expect_rows_in(doc, "### `trim.sails[k]`", markdown_rows(coupling::sail_trim_table()));
  expect_rows_in(doc, "## `wind`",
                 markdown_rows(wind::wind_table()) + markdown_rows(wind::gradient_table(), "gradient."));
  expect_rows_in(doc, "## `aero`", markdown_rows(aero::options_table()));
  expect_rows_in(doc, "## `coupling`", markdown_rows(coupling::coupling_table()));
  expect_rows_in(doc, "## `outputs`", markdown_rows(output_table()));
  expect_rows_in(doc, "## `mast`", markdown_rows(bodies::mast_table()));
  expect_rows_in(doc, "## `hull`", markdown_rows(bodies::hull_table()));
  expect_rows_in(doc, "## `boundary_layer`", markdown_rows(boundary_layer::sail_options_table()));
}

TEST(OptionTables, TheDocsSayWhichVersionThisBuildWrites) {
  const std::string doc = read_file(source("docs/project-format.md"));
  EXPECT_NE(doc.find("version " + std::to_string(kProjectFormatVersion) + ")"), std::string::npos);
}

// Requirement: a version-2 file with the removed "aero.max_steps" loads, with a warning
// naming the key, next to the unknown-key warning.
TEST(OptionTables, AVersion2FileDropsAeroMaxStepsWithAWarning) {
  auto doc = nlohmann::json::parse(read_file(source("resources/examples/test2-trapezoid.json")));
  doc["version"] = 2;
  doc["aero"]["max_steps"] = 80;
  doc["aero"]["colour"] = "red";
  const LoadedProject p = project_from_json_text(doc.dump(), "v2.json");
  EXPECT_EQ(p.file_version, 2);
  ASSERT_EQ(p.warnings.size(), 2u);
  EXPECT_NE(p.warnings[0].find("aero.max_steps"), std::string::npos) << p.warnings[0];
  EXPECT_NE(p.warnings[1].find("aero.colour"), std::string::npos) << p.warnings[1];
  EXPECT_FALSE(project_to_json(p.project)["aero"].contains("max_steps"));
  EXPECT_EQ(project_to_json(p.project)["version"], 3);
}

// Requirement: the examples load to the same Case as before the tables. The canonical
// documents the previous build wrote are in tests/io/data/canonical_v2; they must equal
// today's except for the removed key, the version and the two options now written.
class ExampleCanonical : public ::testing::TestWithParam<const char*> {};

TEST_P(ExampleCanonical, LoadsToTheSameCaseAsVersion2) {
  const std::string name = GetParam();
  nlohmann::json before = nlohmann::json::parse(read_file(source("tests/io/data/canonical_v2/" + name)));
  const LoadedProject now = load_project(source("resources/examples/" + name));
  EXPECT_TRUE(now.warnings.empty());
  nlohmann::json after = nlohmann::json::parse(project_to_json(now.project).dump());
  before["aero"].erase("max_steps");
  before["version"] = 3;
  const aero::Options defaults;
  EXPECT_EQ(after["aero"]["convection_core_fraction"], defaults.convection_core_fraction);
  EXPECT_EQ(after["aero"]["wake_core_growth_per_chord"], defaults.wake_core_growth_per_chord);
  after["aero"].erase("convection_core_fraction");
  after["aero"].erase("wake_core_growth_per_chord");
  // Options added since (steady mode, reference-area kind, the force bound): written with their defaults.
  EXPECT_EQ(after["aero"]["mode"], "time_stepping");
  EXPECT_EQ(after["aero"]["reference_area"], "planform");
  EXPECT_EQ(after["aero"]["spanwise_collocation"], "strip_middle");
  EXPECT_EQ(after["aero"]["steady_wake_relaxations"], defaults.steady_wake_relaxations);
  EXPECT_EQ(after["aero"]["steady_wake_rows"], defaults.steady_wake_rows);
  EXPECT_EQ(after["aero"]["wake_merge_after_chords"], defaults.wake_merge_after_chords);
  EXPECT_EQ(after["aero"]["divergence_force_coefficient"], defaults.divergence_force_coefficient);
  EXPECT_EQ(after["aero"]["velocity_evaluator"], "auto");  // and the treecode's settings
  EXPECT_EQ(after["aero"]["tree_opening_angle"], defaults.tree_opening_angle);
  EXPECT_EQ(after["aero"]["tree_order"], defaults.tree_order);
  EXPECT_EQ(after["aero"]["tree_leaf_size"], defaults.tree_leaf_size);
  EXPECT_EQ(after["aero"]["matrix_free_above_unknowns"], defaults.matrix_free_above_unknowns);
  EXPECT_EQ(after["aero"]["flow_survey_every_steps"], 0);  // the off-body survey: off
  EXPECT_EQ(after["aero"]["flow_survey_seeds_per_height"], defaults.flow_survey_seeds_per_height);
  EXPECT_EQ(after["aero"]["flow_survey_slice_height_fraction"], defaults.flow_survey_slice_height_fraction);
  EXPECT_EQ(after["aero"]["flow_survey_volume_levels"], defaults.flow_survey_volume_levels);
  for (const char* k :
       {"mode", "reference_area", "spanwise_collocation", "steady_wake_relaxations", "steady_wake_rows",
        "wake_merge_after_chords", "divergence_force_coefficient", "velocity_evaluator", "tree_opening_angle",
        "tree_order", "tree_leaf_size", "matrix_free_above_unknowns", "flow_survey_every_steps",
        "flow_survey_seeds_per_height", "flow_survey_slice_height_fraction", "flow_survey_volume_levels"})
    after["aero"].erase(k);
  // max_wake_rows: the examples do not set it; its default is now 0 (tied to the force
  // tolerance) where the previous build wrote 160.
  EXPECT_EQ(before["aero"]["max_wake_rows"], 160);
  EXPECT_EQ(after["aero"]["max_wake_rows"], 0);
  before["aero"].erase("max_wake_rows");
  after["aero"].erase("max_wake_rows");
  // The boundary-layer section, newer than these examples, is written with its defaults (off),
  // except in the sloop, which has since turned the layer on (with lines kept while their
  // face speeds move by at most 0.2 %, docs/boundary-layer.md); the validation examples stay
  // inviscid.
  boundary_layer::SailOptions layer;
  if (name == "default-sloop.json") {
    layer.enabled = true;
    layer.remarch_tolerance = 0.002;
  }
  EXPECT_EQ(after["boundary_layer"],
            nlohmann::json::parse(fields_json(boundary_layer::sail_options_table(), layer).dump()));
  after.erase("boundary_layer");
  // The sailcut family's station factors, newer than these examples, are written with their
  // defaults (0: unused by the examples' families).
  for (auto& sail : after["sails"])
    for (auto& st : sail["plan"]["stations"]) {
      EXPECT_EQ(st["leech_factor"], 0.0);
      EXPECT_EQ(st["luff_factor"], 0.0);
      st.erase("leech_factor");
      st.erase("luff_factor");
    }
  EXPECT_EQ(before, after) << nlohmann::json::diff(before, after).dump(1);
}

INSTANTIATE_TEST_SUITE_P(Examples, ExampleCanonical,
                         ::testing::Values("test1-membrane.json", "test2-trapezoid.json",
                                           "default-sloop.json"));

}  // namespace
}  // namespace telltale::io
