// SPDX-License-Identifier: GPL-3.0-or-later
// Progress display: a self-rewriting line on a terminal, a line every 10 steps otherwise.
#pragma once
#include <string>

#include "coupling/runner.h"

namespace telltale::cli {

class Progress {
 public:
  explicit Progress(bool quiet);
  void step(const coupling::StepRecord& r, int max_steps);
  void done();  ///< ends the terminal line

 private:
  bool quiet_;
  bool tty_;
  bool open_line_ = false;
};

}  // namespace telltale::cli
