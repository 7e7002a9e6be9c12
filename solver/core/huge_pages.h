// SPDX-License-Identifier: GPL-3.0-or-later
// Large dense matrices (the lattice's influence matrix and its LU: 52 MB each at 2,560
// unknowns) on transparent huge pages: a fresh 4 kB page costs a fault at its first touch,
// and the faults of two such matrices were a quarter of a steady AR-8 wing solve's CPU on
// this (virtual) machine (docs/theory.md §3, "Dense LU"); a 2 MB page costs one.
#pragma once
#include <Eigen/Core>
#include <cstddef>

namespace telltale {

/// Asks the kernel to back [data, data + bytes) with transparent huge pages, before its
/// first touch (Linux madvise MADV_HUGEPAGE on the whole pages inside; a no-op for blocks
/// under 4 MB, elsewhere, or where the kernel refuses: only the speed depends on it).
void advise_huge_pages(void* data, std::size_t bytes);

/// An n x n matrix whose storage is so advised; its entries are not initialised.
inline Eigen::MatrixXd huge_page_matrix(Eigen::Index rows, Eigen::Index cols) {
  Eigen::MatrixXd m(rows, cols);
  advise_huge_pages(m.data(), sizeof(double) * static_cast<std::size_t>(m.size()));
  return m;
}

}  // namespace telltale
