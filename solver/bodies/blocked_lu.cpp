// SPDX-License-Identifier: GPL-3.0-or-later
#include "bodies/blocked_lu.h"

#include <omp.h>

#include <Eigen/LU>
#include <algorithm>

#include "core/huge_pages.h"
#include "core/run.h"

// The reference BLAS / LAPACK interface (Fortran: arguments by reference, column-major, a
// hidden length after each character argument), served by OpenBLAS (CMakeLists.txt).
extern "C" {
void dgetrf_(const int* m, const int* n, double* a, const int* lda, int* ipiv, int* info);
void dlaswp_(const int* n, double* a, const int* lda, const int* k1, const int* k2, const int* ipiv,
             const int* incx);
void dtrsm_(const char* side, const char* uplo, const char* transa, const char* diag, const int* m,
            const int* n, const double* alpha, const double* a, const int* lda, double* b, const int* ldb,
            size_t, size_t, size_t, size_t);
void dgemm_(const char* transa, const char* transb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc, size_t, size_t);
}

namespace telltale::bodies {

using Eigen::Index;

namespace {

/// OpenBLAS's OpenMP build takes its team size from omp_get_max_threads() at each call (one
/// thread inside a parallel region): the caller's Eigen thread count for the factorisation,
/// the caller's own setting restored afterwards.
class BlasThreads {
 public:
  explicit BlasThreads(int threads) : saved_(omp_get_max_threads()) {
    omp_set_num_threads(std::max(threads, 1));
  }
  ~BlasThreads() { omp_set_num_threads(saved_); }
  BlasThreads(const BlasThreads&) = delete;
  BlasThreads& operator=(const BlasThreads&) = delete;

 private:
  int saved_;
};

/// The row interchanges of rows [k1, k2) (0-based; ipiv 1-based, LAPACK's) to `cols` columns from `a`.
void swap_rows(double* a, int lda, int cols, int k1, int k2, const int* ipiv) {
  if (cols <= 0) return;
  const int one = 1, lo = k1 + 1, hi = k2;
  dlaswp_(&cols, a, &lda, &lo, &hi, ipiv, &one);
}

}  // namespace

void BlockedLu::compute(const Eigen::MatrixXd& A, const Observer& observer, double tile_multiply_adds,
                        const char* where) {
  valid_ = false;
  checkpoints_ = 0;
  if (lu_.rows() != A.rows() || lu_.cols() != A.cols()) lu_ = huge_page_matrix(A.rows(), A.cols());
  lu_ = A;  // (the storage kept from the last factorisation of this size)
  const int n = static_cast<int>(lu_.rows());
  transpositions_.assign(static_cast<size_t>(n), 0);
  if (n == 0) {
    valid_ = true;
    return;
  }
  auto checkpoint = [&] {
    ++checkpoints_;
    if (observer) observer(checkpoints_);
    throw_if_cancelled(where);
  };
  const BlasThreads team(Eigen::nbThreads());
  double* a = lu_.data();
  std::vector<int> ipiv(static_cast<size_t>(n));  // LAPACK's: 1-based, absolute after each panel
  // Eigen's block size for the top level (partial_lu_impl::blocked_lu: n / 8 in multiples of
  // 16, 8 to 256): a panel of 256 columns keeps the trailing update's GEMM near its peak.
  const int bsize = std::min(std::max(n / 8 / 16 * 16, 8), 256);
  const double one = 1.0, minus_one = -1.0;
  for (int k = 0; k < n; k += bsize) {
    const int bs = std::min(n - k, bsize);
    const int trows = n - k - bs;  // trailing rows (= trailing columns: square)
    const int prows = trows + bs;
    int info = 0;
    // The panel [A11; A21] by LAPACK's partial-pivoting LU (a singular pivot, info > 0, is
    // left as a zero on U's diagonal, as Eigen does: the solve then gives inf / NaN, which
    // the callers' checks name).
    dgetrf_(&prows, &bs, a + k + Index(k) * n, &n, ipiv.data() + k, &info);
    for (int i = k; i < k + bs; ++i) ipiv[size_t(i)] += k;  // to absolute rows
    swap_rows(a, n, k, k, k + bs, ipiv.data());             // the panel's row swaps, to the left columns
    if (trows > 0) {
      double* a12 = a + k + Index(k + bs) * n;
      swap_rows(a + Index(k + bs) * n, n, trows, k, k + bs, ipiv.data());  // and to the right ones
      dtrsm_("L", "L", "N", "U", &bs, &trows, &one, a + k + Index(k) * n, &n, a12, &n, 1, 1, 1, 1);
      checkpoint();
      // A22 -= A21 A12 by tiles of whole block columns and rows.
      const int cols = std::max(bs, static_cast<int>(tile_multiply_adds / (double(bs) * trows)) / bs * bs);
      for (int c0 = 0; c0 < trows; c0 += cols) {
        const int cw = std::min(cols, trows - c0);
        const int rows = std::max(bs, static_cast<int>(tile_multiply_adds / (double(bs) * cw)) / bs * bs);
        for (int r0 = 0; r0 < trows; r0 += rows) {
          const int rh = std::min(rows, trows - r0);
          dgemm_("N", "N", &rh, &cw, &bs, &minus_one, a + (k + bs + r0) + Index(k) * n, &n,
                 a + k + Index(k + bs + c0) * n, &n, &one, a + (k + bs + r0) + Index(k + bs + c0) * n, &n, 1,
                 1);
          checkpoint();
        }
      }
    } else {
      checkpoint();
    }
  }
  for (int i = 0; i < n; ++i) transpositions_[size_t(i)] = ipiv[size_t(i)] - 1;
  valid_ = true;
}

Eigen::VectorXd BlockedLu::solve(const Eigen::Ref<const Eigen::VectorXd>& b) const {
  Eigen::VectorXd x = b;
  for (Index i = 0; i < x.size(); ++i) std::swap(x(i), x(transpositions_[static_cast<size_t>(i)]));
  lu_.triangularView<Eigen::UnitLower>().solveInPlace(x);
  lu_.triangularView<Eigen::Upper>().solveInPlace(x);
  return x;
}

Eigen::VectorXd BlockedLu::solve(const Eigen::Ref<const Eigen::VectorXd>& b, const Checkpoints& cp) const {
  Eigen::VectorXd x = b;
  for (Index i = 0; i < x.size(); ++i) std::swap(x(i), x(transpositions_[static_cast<size_t>(i)]));
  lu_substitute(lu_, x, cp);
  return x;
}

}  // namespace telltale::bodies
