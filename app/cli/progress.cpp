// SPDX-License-Identifier: GPL-3.0-or-later
#include "progress.h"

#include <unistd.h>

#include <cstdio>

namespace telltale::cli {

Progress::Progress(bool quiet) : quiet_(quiet), tty_(::isatty(STDERR_FILENO) != 0) {}

void Progress::step(const coupling::StepRecord& r, int max_steps) {
  if (quiet_) return;
  const auto& F = r.total.force_gff_N;
  if (tty_) {
    std::fprintf(stderr, "\r\033[Kstep %4d/%d  %-9s  thrust %9.2f N  side %9.2f N  defl %.4f m  strain %.4f",
                 r.step, max_steps, coupling::to_string(r.phase).c_str(), -F.x(), F.y(), r.max_deflection_m,
                 r.max_strain);
    open_line_ = true;
  } else if (r.step % 10 == 0 || r.step == 1) {
    std::fprintf(stderr, "step %d/%d %s thrust %.3f N side %.3f N max deflection %.5f m max strain %.5f\n",
                 r.step, max_steps, coupling::to_string(r.phase).c_str(), -F.x(), F.y(), r.max_deflection_m,
                 r.max_strain);
  }
  std::fflush(stderr);
}

void Progress::done() {
  if (open_line_) std::fputc('\n', stderr);
  open_line_ = false;
}

}  // namespace telltale::cli
