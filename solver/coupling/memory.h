// SPDX-License-Identifier: GPL-3.0-or-later
// The memory a case needs, estimated before the first allocation, so that a grid the loader
// accepts but the machine cannot hold is refused with the estimate and the largest grid that
// fits, before any file or folder is written (never a bare std::bad_alloc mid-run).
#pragma once
#include <cstdint>
#include <string>

#include "coupling/case.h"

namespace telltale::coupling {

/// The largest parts of a run's memory [bytes] (the rest is small against them).
struct MemoryEstimate {
  int aero_unknowns = 0;            ///< panels of all sails: the system's size n
  bool matrix_free = false;         ///< aero::uses_matrix_free: no influence matrix formed
  double influence_matrix_B = 0.0;  ///< n x n doubles (0 when matrix-free)
  double factorisation_B = 0.0;     ///< its LU, another n x n; matrix-free: the blocks' LUs
  double gmres_B = 0.0;             ///< the Krylov basis: n x (gmres_max_iterations + 1)
  double wakes_B = 0.0;             ///< every wake ring of coupling.max_steps steps
  double structure_B = 0.0;         ///< membrane nodes, cords and the sparse tangent's LU
  double total_B() const { return influence_matrix_B + factorisation_B + gmres_B + wakes_B + structure_B; }
};

MemoryEstimate estimate_memory(const Case& c);

/// MemAvailable of /proc/meminfo [bytes]; 0 when it cannot be read.
double available_memory_bytes();

/// Throws ValidationError when estimate_memory(c) exceeds `budget_B` (<= 0: the machine's
/// MemAvailable), naming the estimate, its parts, the limit and the largest square aero grid
/// (per sail) that fits. `budget_name` names where a budget came from ("--memory-budget" on
/// the command line, the GUI's environment variable).
void check_memory(const Case& c, double budget_B, const std::string& budget_name = "--memory-budget");

/// "12.8 GB", "340 MB": a byte count for messages.
std::string format_bytes(double bytes);

}  // namespace telltale::coupling
