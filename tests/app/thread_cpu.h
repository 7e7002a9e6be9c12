// SPDX-License-Identifier: GPL-3.0-or-later
// The process's CPU time by thread name (Linux /proc/self/task/*/stat), to see where a
// run's CPU goes in the GUI: the solver's worker and its OpenMP threads, the GUI thread,
// Mesa's llvmpipe rasteriser threads. A measuring aid only: nothing is asserted on it.
#pragma once
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

namespace telltale::test {

/// CPU seconds (user + system) of each live thread, keyed by "name/tid".
inline std::map<std::string, double> thread_cpu_s() {
  std::map<std::string, double> out;
  const double hz = static_cast<double>(sysconf(_SC_CLK_TCK));
  std::error_code ec;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task", ec)) {
    std::ifstream in(task.path() / "stat");
    std::string line;
    if (!std::getline(in, line)) continue;
    const auto open = line.find('('), close = line.rfind(')');
    if (open == std::string::npos || close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    std::string field;
    double utime = 0.0, stime = 0.0;
    for (int k = 3; k <= 15 && rest >> field; ++k) {  // fields 14 and 15: utime, stime (clock ticks)
      if (k == 14) utime = std::stod(field);
      if (k == 15) stime = std::stod(field);
    }
    out[line.substr(open + 1, close - open - 1) + "/" + task.path().filename().string()] =
        (utime + stime) / hz;
  }
  return out;
}

/// Prints the CPU each thread spent since `before` (threads started since count from 0),
/// summed by thread name; `process_cpu_s` is the whole process's over the same time, the
/// rest of which went to threads that have ended since (a run's worker thread).
inline void print_thread_cpu_since(const std::map<std::string, double>& before, double process_cpu_s) {
  std::map<std::string, double> by_name;
  double live = 0.0;
  for (const auto& [key, cpu] : thread_cpu_s()) {
    const auto it = before.find(key);
    const double spent = cpu - (it == before.end() ? 0.0 : it->second);
    by_name[key.substr(0, key.rfind('/'))] += spent;
    live += spent;
  }
  std::fprintf(stderr, "CPU by thread over the run [s]:");
  for (const auto& [name, cpu] : by_name)
    if (cpu > 0.0) std::fprintf(stderr, "  %s %.2f", name.c_str(), cpu);
  std::fprintf(stderr, "  (ended threads) %.2f\n", process_cpu_s - live);
}

}  // namespace telltale::test
