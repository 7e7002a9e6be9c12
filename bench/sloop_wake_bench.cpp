// SPDX-License-Identifier: GPL-3.0-or-later
// The default sloop (resources/examples/default-sloop.json) stepped N times with the direct
// or the treecode wake velocities (aero.velocity_evaluator), one thread: for every step its
// wall and process CPU time, the wake points and the total force. Run by
// bench/sloop_wake_bench.sh (both evaluators, peak memory, the force difference).
//   sloop_wake_bench <direct|treecode|auto> <steps> <coupled|aero> [merge chords, default the example's]
// With auto, each row also says which evaluator summed the step's largest evaluation, its
// pairs N x M and the treecode's own cost estimate (aero/detail/induced_velocity.h).
//   sloop_wake_bench calibrate [largest sheet side, default 100]
// measures the weights of that estimate (aero::tree_cost_pairs): the rolled-up wake sheets of
// tests/aero/wake_sheet.h at a few sizes, direct and treecode, one thread, process CPU; a
// least-squares fit of the treecode's CPU, in direct pairs, less the pairs it sums directly,
// to its M2L terms and its expansion coefficients. Each row also gives the treecode's speed-up
// over the direct sum and its largest point error / the rms speed (every point summed both
// ways): `calibrate 158` measures the 5k, 20k and 50k sheets of tests/aero/treecode_test.cpp.
//   sloop_wake_bench system <chord panels> <span panels> <dense|free>
// one cambered sail (5 m x 15 m, 8 deg, on the mirror, its first wake row) solved once by
// the dense LU or matrix-free (aero/detail/matrix_free.h, the default evaluator), one thread:
// the set-up's and the solve's CPU, GMRES products, what the system keeps and the peak RSS.
#include <time.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "../tests/aero/test_grids.h"
#include "../tests/aero/wake_sheet.h"
#include "aero/detail/induced_velocity.h"
#include "aero/detail/matrix_free.h"
#include "aero/detail/treecode.h"
#include "coupling/runner.h"
#include "io/project.h"

#ifndef TELLTALE_EXAMPLES_DIR
#define TELLTALE_EXAMPLES_DIR "resources/examples"
#endif

namespace {

double cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

int calibrate(int largest_side) {
  using namespace telltale;
  std::printf(
      "segments points pairs near_pairs m2l_terms coefficients direct_cpu_s tree_cpu_s speed_up "
      "largest_error_of_rms tree_in_direct_pairs estimate load\n");
  std::vector<std::array<double, 3>> rows;   // (m2l terms, coefficients x items, residual pairs)
  for (int side : {30, 50, 70, 100, 158}) {  // 50, 100, 158: the 5k, 20k, 50k sheets
    if (side > largest_side) break;
    const aero::testing::WakeSheet sh = aero::testing::wake_sheet(side, side);
    std::vector<Vec3> v(sh.points.size(), Vec3::Zero()), vt = v;
    const double c0 = cpu_s();
    aero::add_induced_velocity(sh.segments, aero::CoreModel::kVatistas2, sh.points, v, 1);
    const double c1 = cpu_s();
    const aero::SegmentTree tree(sh.segments, aero::CoreModel::kVatistas2, aero::TreeSettings{});
    const aero::SegmentTree::Plan plan = tree.plan(sh.points);
    tree.add_velocity(plan, sh.points, vt, 1);
    const double c2 = cpu_s();
    // The treecode's largest point error / the rms speed, against the direct sum at every point
    // (the requirement of tests/aero/treecode_test.cpp: below 1e-4).
    double rms = 0.0, worst = 0.0;
    for (size_t k = 0; k < v.size(); ++k) {
      rms += v[k].squaredNorm();
      worst = std::max(worst, (vt[k] - v[k]).norm());
    }
    rms = std::sqrt(rms / double(v.size()));
    const double N = sh.segments.size(), M = double(sh.points.size()), pairs = N * M;
    const double measured = (c2 - c1) / (c1 - c0) * pairs;
    const int nc = tree.coefficient_count();
    const double estimate = aero::tree_cost_pairs(plan.near_pairs, plan.m2l_terms, M, N, nc);
    double load = 0.0;
    if (FILE* f = std::fopen("/proc/loadavg", "r")) {
      if (std::fscanf(f, "%lf", &load) != 1) load = -1.0;
      std::fclose(f);
    }
    std::printf("%.0f %.0f %.3e %.3e %.3e %d %.3f %.3f %.2f %.2e %.3e %.3e %.2f\n", N, M, pairs,
                plan.near_pairs, plan.m2l_terms, nc, c1 - c0, c2 - c1, (c1 - c0) / (c2 - c1), worst / rms,
                measured, estimate, load);
    rows.push_back({plan.m2l_terms, nc * (M + N), measured - plan.near_pairs});
  }
  Eigen::MatrixXd A(rows.size(), 2);
  Eigen::VectorXd b(rows.size());
  for (size_t k = 0; k < rows.size(); ++k) {
    A(long(k), 0) = rows[k][0];
    A(long(k), 1) = rows[k][1];
    b(long(k)) = rows[k][2];
  }
  const Eigen::VectorXd w = A.colPivHouseholderQr().solve(b);
  std::printf("fit: %.4f direct pairs per M2L term, %.4f per expansion coefficient of a point or segment\n",
              w(0), w(1));
  return 0;
}

double peak_rss_B() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (f == nullptr) return -1.0;
  char line[256];
  double kb = -1.0;
  while (std::fgets(line, sizeof line, f) != nullptr)
    if (std::sscanf(line, "VmHWM: %lf kB", &kb) == 1) break;
  std::fclose(f);
  return kb * 1024.0;
}

int system_bench(int n_chord, int n_span, bool dense) {
  using namespace telltale;
  aero::Options opt;
  opt.threads = 1;
  const Vec3 V(10.0, 1.4, 0.0);  // m/s, 8 deg on the chord
  const aero::Configuration c = aero::test::surfaces(
      {{"sail", aero::test::rectangular_wing(n_chord, n_span, 5.0, 15.0, 0.0, 0.3, 0.06)}});
  const std::vector<aero::SurfaceLattice> surfaces{aero::build_lattice(c.components()[0].grid, opt, "sail")};
  const aero::SurfaceLattice& L = surfaces[0];
  std::vector<Vec3> near(L.shed_line.size());
  for (size_t j = 0; j < near.size(); ++j) near[j] = L.shed_line[j] + 0.05 * V;
  const std::vector<aero::Wake> wakes{aero::start_wake(L, near)};
  const aero::SystemLayout layout = aero::make_layout(surfaces);
  Eigen::VectorXd b(layout.unknowns);
  for (int p = 0; p < layout.unknowns; ++p) b(p) = -V.dot(L.normal[size_t(p)]);
  const double c0 = cpu_s();
  Eigen::VectorXd x;
  double kept = 0.0, c1 = 0.0;
  aero::SolveInfo info;
  if (dense) {
    const Eigen::MatrixXd A = aero::assemble_matrix(layout, surfaces, wakes, opt);
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(A);
    c1 = cpu_s();
    x = lu.solve(b);
    kept = 2.0 * 8.0 * double(A.size());
  } else {
    const aero::MatrixFreeSystem mf(layout, surfaces, wakes, opt);
    c1 = cpu_s();
    x = mf.solve(b, Eigen::VectorXd(), info);
    kept = mf.stored_bytes();
  }
  const double c2 = cpu_s();
  std::printf(
      "unknowns solver setup_cpu_s solve_cpu_s products relative_residual kept_MB peak_rss_MB sum_gamma\n");
  std::printf("%d %s %.2f %.2f %d %.2e %.1f %.1f %.10e\n", layout.unknowns, dense ? "dense" : "free", c1 - c0,
              c2 - c1, info.iterations, info.relative_residual, kept / 1e6, peak_rss_B() / 1e6, x.sum());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace telltale;
  if (argc >= 2 && std::string(argv[1]) == "calibrate")
    return calibrate(argc >= 3 ? std::atoi(argv[2]) : 100);
  if (argc == 5 && std::string(argv[1]) == "system")
    return system_bench(std::atoi(argv[2]), std::atoi(argv[3]), std::string(argv[4]) == "dense");
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr,
                 "usage: %s <direct|treecode|auto> <steps> <coupled|aero> [merge chords]\n"
                 "       %s calibrate [largest sheet side]\n"
                 "       %s system <chord panels> <span panels> <dense|free>\n",
                 argv[0], argv[0], argv[0]);
    return 2;
  }
  io::Project p = io::load_project(std::string(TELLTALE_EXAMPLES_DIR) + "/default-sloop.json").project;
  coupling::Case c = p.analysis;
  c.kind = std::string(argv[3]) == "aero" ? coupling::AnalysisKind::kAero : coupling::AnalysisKind::kCoupled;
  c.aero.threads = 1;
  const std::string e = argv[1];
  c.aero.velocity_evaluator = e == "treecode" ? aero::VelocityEvaluator::kTreecode
                              : e == "auto"   ? aero::VelocityEvaluator::kAuto
                                              : aero::VelocityEvaluator::kDirect;
  if (argc == 5) c.aero.wake_merge_after_chords = std::atof(argv[4]);  // 0: no far-wake merging
  const int steps = std::atoi(argv[2]);
  c.coupling.max_steps = steps;
  coupling::Runner r(std::move(c));
  std::printf("step wall_s cpu_s wake_points Fx_N Fy_N Fz_N largest_by pairs tree_estimate\n");
  for (int n = 1; n <= steps; ++n) {
    const double c0 = cpu_s();
    const auto t0 = std::chrono::steady_clock::now();
    const coupling::StepRecord rec = r.advance();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = cpu_s() - c0;
    size_t points = 0;
    const coupling::Snapshot s = r.snapshot();
    aero::WakeEvaluatorStats st;
    if (s.aero) {
      for (const aero::WakeSnapshot& w : s.aero->wakes) points += w.points_gff_m.size();
      st = s.aero->wake_evaluator;
    }
    const Vec3 F = rec.total.force_gff_N;
    std::printf("%d %.4f %.4f %zu %.10e %.10e %.10e %s %.3e %.3e\n", n, wall, cpu, points, F.x(), F.y(),
                F.z(), st.largest_by_tree ? "tree" : "direct", st.largest_pairs, st.largest_tree_cost_pairs);
  }
  return 0;
}
