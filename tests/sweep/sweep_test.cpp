// SPDX-License-Identifier: GPL-3.0-or-later
// The sweep file (expansion, refusals before the first case), the completion markers, the
// gathered table and the Slurm scripts, without running a solver.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <string>

#include "io/atomic_file.h"
#include "io/project.h"
#include "sweep/case_store.h"
#include "sweep/slurm_script.h"
#include "sweep/sweep_file.h"
#include "sweep/sweep_table.h"
#include "tests/common/scratch.h"

namespace telltale::sweep {
namespace {

namespace fs = std::filesystem;
using tests::scratch_dir;
using json = nlohmann::json;

const std::string kTest2 =
    (fs::path(TELLTALE_SOURCE_DIR) / "resources" / "examples" / "test2-trapezoid.json").string();

// A sweep document over the Test 2 sail; `extra` is merged into it.
json doc(const json& extra = json::object()) {
  json d = {{"format", "telltale-sweep"},
            {"version", 1},
            {"project", kTest2},
            {"axes",
             {{{"path", "wind.apparent_angle_deg"}, {"values", {20, 25, 30}}},
              {{"path", "sails[0].plan.sheeting_angle_deg"},
               {"range", {{"from", 10}, {"to", 11}, {"step", 0.5}}}}}}};
  d.merge_patch(extra);
  return d;
}

// The message of the SweepError thrown for `d` ("" if none).
std::string refusal(const json& d) {
  try {
    (void)sweep_from_json(d, fs::path(TELLTALE_SOURCE_DIR));
  } catch (const SweepError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepFile, ProductExpandsWithTheLastAxisFastest) {
  const SweepSpec s = sweep_from_json(doc(), fs::path(TELLTALE_SOURCE_DIR));
  ASSERT_EQ(s.case_count(), 9u);
  EXPECT_EQ(s.case_values(0), (std::vector<double>{20, 10}));
  EXPECT_EQ(s.case_values(1), (std::vector<double>{20, 10.5}));
  EXPECT_EQ(s.case_values(5), (std::vector<double>{25, 11}));
  EXPECT_EQ(s.case_values(8), (std::vector<double>{30, 11}));
  // The case's project is the base with the two fields set, and loads.
  const auto p = io::project_from_json_text(s.case_project(5).dump(), "case 5").project;
  EXPECT_EQ(p.analysis.wind.apparent_angle_deg, 25.0);
  EXPECT_EQ(p.analysis.sails.at(0).plan.sheeting_angle_deg, 11.0);
  EXPECT_EQ(s.figures, default_figures());
}

TEST(SweepFile, RangeValuesAreComputedFromTheirIndexNotAccumulated) {
  // Ten steps of 0.1 accumulated give 0.9999999999999999; from + k * step gives 1 exactly
  // at k = 10 (0.1 * 10 rounds to 1), and the end point counts when it is a whole number
  // of steps away.
  const SweepSpec s = sweep_from_json(
      doc({{"axes",
            {{{"path", "wind.apparent_angle_deg"}, {"range", {{"from", 0}, {"to", 1}, {"step", 0.1}}}}}}}),
      TELLTALE_SOURCE_DIR);
  ASSERT_EQ(s.case_count(), 11u);
  EXPECT_EQ(s.case_values(10)[0], 1.0);
  EXPECT_EQ(s.case_values(3)[0], 3 * 0.1);
  const SweepSpec c = sweep_from_json(
      doc({{"axes",
            {{{"path", "wind.apparent_angle_deg"}, {"range", {{"from", 20}, {"to", 30}, {"count", 5}}}}}}}),
      TELLTALE_SOURCE_DIR);
  ASSERT_EQ(c.case_count(), 5u);
  EXPECT_EQ(c.case_values(1)[0], 22.5);
  EXPECT_EQ(c.case_values(4)[0], 30.0);
}

TEST(SweepFile, ListCombinationsAndIntegerFields) {
  const SweepSpec s = sweep_from_json(
      doc({{"combine", "list"},
           {"axes", {{{"path", "wind.apparent_angle_deg"}}, {{"path", "coupling.max_steps"}}}},
           {"cases", {{20, 5}, {35, 7}}}}),
      TELLTALE_SOURCE_DIR);
  ASSERT_EQ(s.case_count(), 2u);
  EXPECT_EQ(s.case_values(1), (std::vector<double>{35, 7}));
  const json p = json::parse(s.case_project(1).dump());
  EXPECT_TRUE(p["coupling"]["max_steps"].is_number_integer());  // written as an integer
  EXPECT_EQ(p["coupling"]["max_steps"].get<int>(), 7);
}

TEST(SweepFile, UnknownKeysAndMalformedFieldsAreRefusedWithTheirPath) {
  EXPECT_NE(refusal(doc({{"colour", "red"}})).find("colour"), std::string::npos);
  EXPECT_NE(refusal(doc({{"format", "telltale-project"}})).find("format"), std::string::npos);
  EXPECT_NE(refusal(doc({{"version", 2}})).find("version = 2"), std::string::npos);
  const std::string both = refusal(
      doc({{"axes", {{{"path", "wind.apparent_angle_deg"}, {"values", {1}}, {"range", {{"from", 0}}}}}}}));
  EXPECT_NE(both.find("axes[0]: give exactly one of \"values\" and \"range\""), std::string::npos) << both;
  const std::string step = refusal(doc(
      {{"axes", {{{"path", "wind.apparent_angle_deg"}, {"range", {{"from", 0}, {"to", 1}, {"step", 0}}}}}}}));
  EXPECT_NE(step.find("axes[0].range.step = 0"), std::string::npos) << step;
  EXPECT_NE(refusal(doc({{"slurm", {{"time_limit", "1h"}}}})).find("slurm.time_limit"), std::string::npos);
  EXPECT_NE(refusal(doc({{"slurm", {{"cases_per_task", 0}}}})).find("slurm.cases_per_task = 0"),
            std::string::npos);
  EXPECT_NE(refusal(doc({{"outputs", {{"files", {"../x"}}}}})).find("outputs.files[0]"), std::string::npos);
  EXPECT_NE(refusal(doc({{"project", "no-such-project.json"}})).find("project:"), std::string::npos);
}

TEST(SweepFile, AnAxisMustNameANumericFieldOfTheProject) {
  const std::string none = refusal(doc({{"axes", {{{"path", "wind.apparent_angel_deg"}, {"values", {1}}}}}}));
  EXPECT_NE(none.find("axes[0].path = \"wind.apparent_angel_deg\": no such field in the project"),
            std::string::npos)
      << none;
  const std::string text =
      refusal(doc({{"axes", {{{"path", "sails[0].plan.camber_family"}, {"values", {1}}}}}}));
  EXPECT_NE(text.find("not a numeric field (it holds string)"), std::string::npos) << text;
  const std::string sail =
      refusal(doc({{"axes", {{{"path", "sails[1].plan.foot_chord_m"}, {"values", {1}}}}}}));
  EXPECT_NE(sail.find("no such field"), std::string::npos) << sail;  // Test 2 has one sail
  const std::string bad = refusal(doc({{"axes", {{{"path", "wind..x"}, {"values", {1}}}}}}));
  EXPECT_NE(bad.find("not a JSON path"), std::string::npos) << bad;
  // A component of a point is a numeric field too.
  EXPECT_EQ(refusal(doc({{"axes", {{{"path", "sails[0].plan.head_gff_m[2]"}, {"values", {10, 12}}}}}})), "");
}

TEST(SweepFile, ARangeThatMakesAnInvalidProjectIsRefusedUpFrontWithTheLimit) {
  // sheeting_angle_deg is limited to -45 .. 60 deg by its option table: 50..70 step 5 makes
  // cases 2 and 3 (65 and 70) invalid, reported as one line with the field and the limit.
  const std::string m = refusal(doc({{"axes",
                                      {{{"path", "sails[0].plan.sheeting_angle_deg"},
                                        {"range", {{"from", 50}, {"to", 70}, {"step", 5}}}}}}}));
  EXPECT_NE(m.find("case 3 (sails[0].plan.sheeting_angle_deg = 65) and 1 more"), std::string::npos) << m;
  EXPECT_NE(m.find("-45 deg <= sails[0].plan.sheeting_angle_deg <= 60 deg"), std::string::npos) << m;
  // A fractional value for an integer field.
  const std::string i = refusal(doc({{"axes", {{{"path", "coupling.max_steps"}, {"values", {10, 10.5}}}}}}));
  EXPECT_NE(i.find("coupling.max_steps: expected an integer"), std::string::npos) << i;
  // A cross-field rule of the discipline validator, not only a field's own range: the luff
  // curve (field range -5 .. 5 m) must stay within 10% of the 10 m luff.
  const std::string x =
      refusal(doc({{"axes", {{{"path", "sails[0].plan.luff_curve_m"}, {"values", {0.5, 4}}}}}}));
  EXPECT_NE(x.find("case 1 (sails[0].plan.luff_curve_m = 4): "), std::string::npos) << x;
  EXPECT_EQ(x.find("case 0 "), std::string::npos) << x;
}

TEST(SweepFile, ProjectPathIsRelativeToTheSweepFile) {
  const fs::path d = scratch_dir("rel");
  fs::create_directories(d / "projects");
  fs::copy_file(kTest2, d / "projects" / "t2.json");
  json s = doc();
  s["project"] = "projects/t2.json";
  io::write_file_atomic(d / "sweep.json", s.dump());
  const SweepSpec spec = read_sweep(d / "sweep.json");
  EXPECT_EQ(spec.project_file, fs::absolute(d / "projects" / "t2.json").lexically_normal());
  EXPECT_EQ(spec.file, fs::absolute(d / "sweep.json"));
}

TEST(SweepFile, ExactNumberReadsBackToTheSameDouble) {
  for (double x : {0.1, 1.0 / 3.0, 25.0, -1e-300, 6.02214076e23, 0.30000000000000004}) {
    const std::string s = exact_number(x);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), x) << s;
  }
  EXPECT_EQ(exact_number(25.0), "25");
  EXPECT_EQ(exact_number(0.1), "0.1");
}

// A finished case folder made by hand: a summary.json, a log, a file not kept.
void fake_run(const fs::path& dir, double thrust) {
  io::write_file_atomic(
      dir / "summary.json",
      json{{"steps", 12}, {"message", "step limit"}, {"final", {{"thrust_N", thrust}}}}.dump());
  io::write_file_atomic(dir / "log.txt", "telltale-cli: warning: x\ntelltale-cli: the lattice diverged\n");
  io::write_file_atomic(dir / "flying_shape.obj", "o sail\n");
}

TEST(SweepCases, AMarkerCompletesACaseOnlyForItsOwnInputs) {
  const fs::path out = scratch_dir("out");
  const SweepSpec s = sweep_from_json(
      doc({{"outputs", {{"figures", {"final.thrust_N", "steps", "final.nope"}}}}}), TELLTALE_SOURCE_DIR);
  EXPECT_FALSE(read_complete(s, out, 4));
  const fs::path dir = prepare_case(s, out, 4);
  EXPECT_EQ(dir, out / "cases" / "case-00004");
  EXPECT_TRUE(fs::exists(dir / "project.json"));
  fake_run(dir, 123.25);
  EXPECT_FALSE(read_complete(s, out, 4));  // results but no marker: incomplete
  const CaseRecord r = finish_case(s, out, 4, 0, 1.5, "2026-01-01T00:00:00Z");
  EXPECT_EQ(r.status, CaseStatus::kConverged);
  EXPECT_FALSE(fs::exists(dir / "flying_shape.obj"));  // not kept
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  const auto back = read_complete(s, out, 4);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->figures["final.thrust_N"].get<double>(), 123.25);
  EXPECT_EQ(back->figures["steps"].get<int>(), 12);
  EXPECT_TRUE(back->figures["final.nope"].is_null());
  EXPECT_NE(back->reason.find("not in summary.json: final.nope"), std::string::npos) << back->reason;
  EXPECT_EQ(back->inputs, s.case_values(4));
  // The same folder under a sweep whose case 4 has other values is not complete.
  const SweepSpec other = sweep_from_json(
      doc({{"axes", {{{"path", "wind.apparent_angle_deg"}, {"values", {21, 22, 23, 24, 26}}}}}}),
      TELLTALE_SOURCE_DIR);
  EXPECT_FALSE(read_complete(other, out, 4));
  // A corrupt marker (a torn write cannot happen: it is renamed in; a hand edit can).
  io::write_file_atomic(dir / kMarkerName, "{\"format\": ");
  EXPECT_FALSE(read_complete(s, out, 4));
  // prepare_case empties the folder.
  prepare_case(s, out, 4);
  EXPECT_FALSE(fs::exists(dir / "summary.json"));
  EXPECT_FALSE(fs::exists(dir / kMarkerName));
}

TEST(SweepCases, FailuresKeepTheirReasonAndInterruptionsStayIncomplete) {
  const fs::path out = scratch_dir("out");
  const SweepSpec s =
      sweep_from_json(doc({{"outputs", {{"figures", {"steps", "final.thrust_N"}}}}}), TELLTALE_SOURCE_DIR);
  fake_run(prepare_case(s, out, 0), 1);
  EXPECT_EQ(finish_case(s, out, 0, 1, 0, "").reason, "telltale-cli: the lattice diverged");
  fake_run(prepare_case(s, out, 1), 1);
  EXPECT_EQ(finish_case(s, out, 1, 128 + SIGSEGV, 0, "").reason, "the run crashed (SIGSEGV)");
  fake_run(prepare_case(s, out, 2), 1);
  const CaseRecord limit = finish_case(s, out, 2, 3, 0, "");
  EXPECT_EQ(limit.status, CaseStatus::kStepLimit);
  EXPECT_EQ(limit.reason, "step limit");
  EXPECT_FALSE(is_outcome(130));
  EXPECT_FALSE(is_outcome(128 + SIGKILL));
  EXPECT_FALSE(is_outcome(128 + SIGTERM));
  EXPECT_TRUE(is_outcome(128 + SIGSEGV));
  EXPECT_TRUE(is_outcome(1));

  const Table t = gather(s, out);
  ASSERT_EQ(t.rows.size(), 9u);
  EXPECT_EQ(t.complete, 3u);
  EXPECT_EQ(t.failed, 2u);
  EXPECT_EQ(t.incomplete, 6u);
  write_table(s, out, t);
  const std::string csv = io::read_file(out / "sweep.csv");
  const std::string head =
      "case,status,wind.apparent_angle_deg,sails[0].plan.sheeting_angle_deg,steps,final.thrust_N,reason\n";
  EXPECT_EQ(csv.substr(0, head.size()), head);
  EXPECT_NE(csv.find("\n0,failed,20,10,12,1,telltale-cli: the lattice diverged\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n3,incomplete,25,10,"), std::string::npos) << csv;
  const json j = json::parse(io::read_file(out / "sweep.json"));
  EXPECT_EQ(j["counts"]["failed"].get<int>(), 2);
  EXPECT_EQ(j["cases"].size(), 9u);
  EXPECT_EQ(j["cases"][2]["status"], "step_limit");
}

TEST(SweepSlurm, ArraySpecJoinsRunsOfIdsAndThrottles) {
  EXPECT_EQ(array_spec({0, 1, 2, 3}, 2), "0-3%2");
  EXPECT_EQ(array_spec({1, 3, 5, 6, 7}, 0), "1,3,5-7");
  EXPECT_EQ(array_spec({4}, 0), "4");
  EXPECT_EQ(shell_quote("a'b c"), "'a'\\''b c'");
}

TEST(SweepSlurm, ScriptsCarryTheLimitsAndOnlyTheIncompleteChunks) {
  const fs::path out = scratch_dir("out");
  json d = doc({{"slurm",
                 {{"cases_per_task", 3},
                  {"max_running_tasks", 2},
                  {"time_limit", "00:20:00"},
                  {"memory_mb", 1500},
                  {"partition", "short"}}}});
  const fs::path sweep_file = out / "s.json";
  io::write_file_atomic(sweep_file, d.dump());
  const SweepSpec s = read_sweep(sweep_file);
  // Chunk 1 (cases 3, 4, 5) complete: not in the array.
  for (size_t k : {3u, 4u, 5u}) {
    fake_run(prepare_case(s, out, k), 1);
    finish_case(s, out, k, 0, 0, "");
  }
  const SlurmPlan p = write_slurm_scripts(s, out, "/shared/bin/telltale-cli");
  EXPECT_EQ(p.chunk_total, 3u);
  EXPECT_EQ(p.chunks, (std::vector<size_t>{0, 2}));
  EXPECT_EQ(p.array_spec, "0,2%2");
  const std::string a = io::read_file(p.array_script);
  for (const std::string& line : std::vector<std::string>{
           "#SBATCH --array=0,2%2\n", "#SBATCH --time=00:20:00\n", "#SBATCH --mem=1500M\n",
           "#SBATCH --partition=short\n", "#SBATCH --cpus-per-task=1\n",
           "#SBATCH --output=" +
               (fs::absolute(out) / "slurm/logs/task-%A_%a.out").lexically_normal().string() + "\n",
           "#SBATCH --error=" +
               (fs::absolute(out) / "slurm/logs/task-%A_%a.err").lexically_normal().string() + "\n",
           std::string("exec '/shared/bin/telltale-cli' sweep '") + fs::absolute(sweep_file).string() + "'"})
    EXPECT_NE(a.find(line), std::string::npos) << line << "\nin\n" << a;
  EXPECT_NE(a.find("--chunk \"$SLURM_ARRAY_TASK_ID\""), std::string::npos);
  EXPECT_NE(io::read_file(p.gather_script).find("--gather-only"), std::string::npos);
  EXPECT_NE(io::read_file(p.submit_script).find("--dependency=afterany:\"$array\""), std::string::npos);
}

TEST(SweepTable, ReadsBackAndGroupsAFigureAgainstAnAxis) {
  const fs::path out = scratch_dir("out");
  // 3 AWA x 3 sheeting; thrust = AWA + sheeting / 10 made by hand; case 4 failed (no figure).
  const SweepSpec s =
      sweep_from_json(doc({{"outputs", {{"figures", {"final.thrust_N"}}}}}), TELLTALE_SOURCE_DIR);
  for (size_t k = 0; k < s.case_count(); ++k) {
    const auto v = s.case_values(k);
    fake_run(prepare_case(s, out, k), v[0] + v[1] / 10);
    if (k == 4) std::filesystem::remove(case_dir(out, k, s.case_count()) / "summary.json");
    finish_case(s, out, k, k == 4 ? 1 : 0, 0, "");
  }
  write_table(s, out, gather(s, out));
  const TableData t = read_table(out / "sweep.json");
  EXPECT_EQ(t.axes,
            (std::vector<std::string>{"wind.apparent_angle_deg", "sails[0].plan.sheeting_angle_deg"}));
  ASSERT_EQ(t.rows.size(), 9u);
  EXPECT_EQ(t.rows[4].status, "failed");
  EXPECT_FALSE(t.rows[4].figures[0]);
  // Thrust against sheeting: one curve per AWA, three points each but the failed one.
  const auto c = curves(t, 1, 0);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[1].label, "wind.apparent_angle_deg = 25");
  ASSERT_EQ(c[1].points.size(), 2u);
  EXPECT_EQ(c[1].points[0], (std::pair<double, double>{10, 26}));
  EXPECT_EQ(c[1].points[1], (std::pair<double, double>{11, 25 + 1.1}));
  // Against AWA: one curve per sheeting angle.
  const auto a = curves(t, 0, 0);
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].label, "sails[0].plan.sheeting_angle_deg = 10");
  EXPECT_EQ(a[0].points.size(), 3u);
  EXPECT_THROW(read_table(out / "sweep.csv"), io::IoError);
}

}  // namespace
}  // namespace telltale::sweep
