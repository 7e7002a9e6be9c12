// SPDX-License-Identifier: GPL-3.0-or-later
// `telltale-cli verify`: the validation cases of docs/validation.md, run through the
// discipline libraries, as a table (case, source, reference, computed, error, pass/fail).
#pragma once
#include <string>
#include <vector>

namespace telltale::cli {

struct VerifyArgs {
  std::string out_dir;       ///< empty: print only
  std::string examples_dir;  ///< empty: the source tree's resources/examples
  bool quick = false;
};

struct VerifyRow {
  std::string case_name;
  std::string source;  ///< docs/validation.md heading
  double reference = 0.0;
  double computed = 0.0;
  double error = 0.0;      ///< computed - reference, or relative, as `error_kind` says
  std::string error_kind;  ///< "rel" or "abs"
  std::string criterion;   ///< what "pass" means
  bool pass = false;
};

/// Runs every case; exit status 0 if all pass, 1 otherwise.
int verify_command(const VerifyArgs& args);

/// The cases themselves (also used by the CLI tests).
std::vector<VerifyRow> run_verification(const std::string& examples_dir, bool quick);

}  // namespace telltale::cli
