// SPDX-License-Identifier: GPL-3.0-or-later
// Biot-Savart law of a straight segment (Katz & Plotkin, Low-Speed Aerodynamics, eq. 10.115)
// with an algebraic core (Vatistas, Kozel & Mih 1991, n = 1 or 2): the 1/h^2 of the line
// vortex becomes h / (h^2 + d^2) (n = 1) or h / sqrt(h^4 + d^4) (n = 2), h the
// perpendicular distance. With |r1 x r2| = h |r0| the core is added in the same units.
#include "aero/detail/biot_savart.h"

#include <immintrin.h>
#include <omp.h>

#include <cmath>

#include "core/constants.h"
#include "core/run.h"

namespace telltale::aero {
namespace {

constexpr double kInv4Pi = 1.0 / (4.0 * constants::kPi);
constexpr double kTinyLength2 = 1e-30;      // m^2: keeps r / |r| finite at a segment end
constexpr double kMinRelDistance2 = 1e-12;  // h >= 1e-6 |r0|: the self term at a midpoint is 0

/// Unit-circulation velocity of segment (a, b) at p, times 4 pi (accumulated by callers).
template <CoreModel M>
__attribute__((always_inline)) inline void kernel(double px, double py, double pz, double ax, double ay,
                                                  double az, double bx, double by, double bz, double core,
                                                  double& vx, double& vy, double& vz) {
  const double r1x = px - ax, r1y = py - ay, r1z = pz - az;
  const double r2x = px - bx, r2y = py - by, r2z = pz - bz;
  const double r0x = bx - ax, r0y = by - ay, r0z = bz - az;
  const double cx = r1y * r2z - r1z * r2y;
  const double cy = r1z * r2x - r1x * r2z;
  const double cz = r1x * r2y - r1y * r2x;
  const double c2 = cx * cx + cy * cy + cz * cz;
  const double r1n = std::sqrt(r1x * r1x + r1y * r1y + r1z * r1z + kTinyLength2);
  const double r2n = std::sqrt(r2x * r2x + r2y * r2y + r2z * r2z + kTinyLength2);
  const double k = (r0x * r1x + r0y * r1y + r0z * r1z) / r1n - (r0x * r2x + r0y * r2y + r0z * r2z) / r2n;
  const double r0sq = r0x * r0x + r0y * r0y + r0z * r0z;
  double denom;
  if constexpr (M == CoreModel::kVatistas1) {
    denom = c2 + core;
  } else if constexpr (M == CoreModel::kVatistas2) {
    denom = std::sqrt(c2 * c2 + core);
  } else {
    denom = c2;
  }
  const double floor = kMinRelDistance2 * r0sq * r0sq + 1e-300;
  denom = denom > floor ? denom : floor;
  const double f = k / denom;
  vx = f * cx;
  vy = f * cy;
  vz = f * cz;
}

template <CoreModel M>
__attribute__((always_inline)) inline Vec3 sum_at_impl(const SegmentSet& s, const Vec3& p, int first = 0,
                                                       int last = -1) {
  double sx = 0.0, sy = 0.0, sz = 0.0;
  const int n = last < 0 ? s.size() : last;
  const double *ax = s.ax.data(), *ay = s.ay.data(), *az = s.az.data();
  const double *bx = s.bx.data(), *by = s.by.data(), *bz = s.bz.data();
  const double *g = s.gamma.data(), *core = s.core_term.data();
  const double px = p.x(), py = p.y(), pz = p.z();
#pragma omp simd reduction(+ : sx, sy, sz)
  for (int k = first; k < n; ++k) {
    double vx, vy, vz;
    kernel<M>(px, py, pz, ax[k], ay[k], az[k], bx[k], by[k], bz[k], core[k], vx, vy, vz);
    sx += g[k] * vx;
    sy += g[k] * vy;
    sz += g[k] * vz;
  }
  return Vec3(sx, sy, sz) * kInv4Pi;
}

template <CoreModel M>
__attribute__((always_inline)) inline void normal_row_impl(const SegmentSet& s, const Vec3& p,
                                                           const Vec3& nrm, double* out) {
  const int n = s.size();
  const double *ax = s.ax.data(), *ay = s.ay.data(), *az = s.az.data();
  const double *bx = s.bx.data(), *by = s.by.data(), *bz = s.bz.data();
  const double *g = s.gamma.data(), *core = s.core_term.data();
  const double px = p.x(), py = p.y(), pz = p.z();
  const double nx = nrm.x() * kInv4Pi, ny = nrm.y() * kInv4Pi, nz = nrm.z() * kInv4Pi;
#pragma omp simd
  for (int k = 0; k < n; ++k) {
    double vx, vy, vz;
    kernel<M>(px, py, pz, ax[k], ay[k], az[k], bx[k], by[k], bz[k], core[k], vx, vy, vz);
    out[k] = g[k] * (nx * vx + ny * vy + nz * vz);
  }
}

#if defined(__x86_64__) && !defined(__SANITIZE_THREAD__)
#define TELLTALE_RSQRT_KERNEL 1
/// 1 / sqrt(x) to double precision without a square root or a divide: the 14-bit estimate
/// of AVX-512 and two Newton steps (FMA only; relative error 2^-14 -> 1.5 e^2 -> ~1e-16).
__attribute__((target("avx512f"), always_inline)) inline __m512d rsqrt_newton(__m512d x) {
  const __m512d h = _mm512_mul_pd(x, _mm512_set1_pd(0.5)), c = _mm512_set1_pd(1.5);
  __m512d y = _mm512_maskz_rsqrt14_pd(0xFF, x);
  y = _mm512_mul_pd(y, _mm512_fnmadd_pd(h, _mm512_mul_pd(y, y), c));
  return _mm512_mul_pd(y, _mm512_fnmadd_pd(h, _mm512_mul_pd(y, y), c));
}

/// kernel<kVatistas2> summed over segments [first, last) at p, with its 3 square roots and
/// 3 divides replaced by three reciprocal square roots (docs/theory.md §3, "Cheaper kernel"):
/// k / max(sqrt(c^4 + core), floor) = k rsqrt(max(c^4 + core, floor^2)). The same quantities
/// to about 1e-16 of each, not bit for bit; 8 segments a pass, the tail masked.
__attribute__((target("avx512f"))) Vec3 sum_v2_avx512(const SegmentSet& s, const Vec3& p, int first,
                                                      int last) {
  const int n = last < 0 ? s.size() : last;
  const double *ax = s.ax.data(), *ay = s.ay.data(), *az = s.az.data();
  const double *bx = s.bx.data(), *by = s.by.data(), *bz = s.bz.data();
  const double *g = s.gamma.data(), *core = s.core_term.data();
  const __m512d px = _mm512_set1_pd(p.x()), py = _mm512_set1_pd(p.y()), pz = _mm512_set1_pd(p.z());
  const __m512d tiny = _mm512_set1_pd(kTinyLength2), rel = _mm512_set1_pd(kMinRelDistance2),
                least = _mm512_set1_pd(1e-300);
  __m512d sx = _mm512_setzero_pd(), sy = _mm512_setzero_pd(), sz = _mm512_setzero_pd();
  for (int k = first; k < n; k += 8) {
    const __mmask8 m = n - k >= 8 ? __mmask8(0xFF) : __mmask8((1u << (n - k)) - 1u);
    const __m512d Ax = _mm512_maskz_loadu_pd(m, ax + k), Ay = _mm512_maskz_loadu_pd(m, ay + k),
                  Az = _mm512_maskz_loadu_pd(m, az + k), Bx = _mm512_maskz_loadu_pd(m, bx + k),
                  By = _mm512_maskz_loadu_pd(m, by + k), Bz = _mm512_maskz_loadu_pd(m, bz + k);
    const __m512d G = _mm512_maskz_loadu_pd(m, g + k), C = _mm512_maskz_loadu_pd(m, core + k);
    const __m512d r1x = _mm512_sub_pd(px, Ax), r1y = _mm512_sub_pd(py, Ay), r1z = _mm512_sub_pd(pz, Az);
    const __m512d r2x = _mm512_sub_pd(px, Bx), r2y = _mm512_sub_pd(py, By), r2z = _mm512_sub_pd(pz, Bz);
    const __m512d r0x = _mm512_sub_pd(Bx, Ax), r0y = _mm512_sub_pd(By, Ay), r0z = _mm512_sub_pd(Bz, Az);
    const __m512d cx = _mm512_fmsub_pd(r1y, r2z, _mm512_mul_pd(r1z, r2y));
    const __m512d cy = _mm512_fmsub_pd(r1z, r2x, _mm512_mul_pd(r1x, r2z));
    const __m512d cz = _mm512_fmsub_pd(r1x, r2y, _mm512_mul_pd(r1y, r2x));
    const __m512d c2 = _mm512_fmadd_pd(cx, cx, _mm512_fmadd_pd(cy, cy, _mm512_mul_pd(cz, cz)));
    const __m512d q1 = _mm512_fmadd_pd(r1x, r1x, _mm512_fmadd_pd(r1y, r1y, _mm512_fmadd_pd(r1z, r1z, tiny)));
    const __m512d q2 = _mm512_fmadd_pd(r2x, r2x, _mm512_fmadd_pd(r2y, r2y, _mm512_fmadd_pd(r2z, r2z, tiny)));
    const __m512d d1 = _mm512_fmadd_pd(r0x, r1x, _mm512_fmadd_pd(r0y, r1y, _mm512_mul_pd(r0z, r1z)));
    const __m512d d2 = _mm512_fmadd_pd(r0x, r2x, _mm512_fmadd_pd(r0y, r2y, _mm512_mul_pd(r0z, r2z)));
    const __m512d kk = _mm512_fmsub_pd(d1, rsqrt_newton(q1), _mm512_mul_pd(d2, rsqrt_newton(q2)));
    const __m512d r0sq = _mm512_fmadd_pd(r0x, r0x, _mm512_fmadd_pd(r0y, r0y, _mm512_mul_pd(r0z, r0z)));
    const __m512d fl = _mm512_mul_pd(rel, _mm512_mul_pd(r0sq, r0sq));
    const __m512d D = _mm512_maskz_max_pd(
        0xFF, _mm512_maskz_max_pd(0xFF, _mm512_fmadd_pd(c2, c2, C), _mm512_mul_pd(fl, fl)), least);
    const __m512d f = _mm512_mul_pd(G, _mm512_mul_pd(kk, rsqrt_newton(D)));
    sx = _mm512_fmadd_pd(f, cx, sx);
    sy = _mm512_fmadd_pd(f, cy, sy);
    sz = _mm512_fmadd_pd(f, cz, sz);
  }
  alignas(64) double t[3][8];  // (not _mm512_reduce_add_pd: GCC 12 warns inside it)
  _mm512_store_pd(t[0], sx);
  _mm512_store_pd(t[1], sy);
  _mm512_store_pd(t[2], sz);
  double r[3] = {0.0, 0.0, 0.0};
  for (int c = 0; c < 3; ++c)
    for (int l = 0; l < 8; ++l) r[c] += t[c][l];
  return Vec3(r[0], r[1], r[2]) * kInv4Pi;
}

bool has_avx512f() {
  static const bool yes = [] {
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx512f") != 0;
  }();
  return yes;
}
#endif

// Runtime ISA dispatch (GCC ifunc): AVX-512 / AVX2 where the CPU has them, SSE2 otherwise.
// Not under ThreadSanitizer: the ifunc resolver runs while the dynamic loader relocates, before
// TSan's runtime is up, and its instrumented code crashes there (the TSan build of
// scripts/build.sh segfaulted at start-up); the portable version is as correct.
#if defined(__SANITIZE_THREAD__)
#define TELLTALE_CLONES
#else
#define TELLTALE_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#endif
TELLTALE_CLONES Vec3 sum_at_v1(const SegmentSet& s, const Vec3& p) {
  return sum_at_impl<CoreModel::kVatistas1>(s, p);
}
TELLTALE_CLONES Vec3 sum_at_v2_clones(const SegmentSet& s, const Vec3& p, int a, int b) {
  return sum_at_impl<CoreModel::kVatistas2>(s, p, a, b);
}
Vec3 range_v2(const SegmentSet& s, const Vec3& p, int a, int b) {
#ifdef TELLTALE_RSQRT_KERNEL
  if (has_avx512f()) return sum_v2_avx512(s, p, a, b);
#endif
  return sum_at_v2_clones(s, p, a, b);
}
Vec3 sum_at_v2(const SegmentSet& s, const Vec3& p) {
  return range_v2(s, p, 0, -1);
}
TELLTALE_CLONES Vec3 sum_at_s(const SegmentSet& s, const Vec3& p) {
  return sum_at_impl<CoreModel::kSingular>(s, p);
}
TELLTALE_CLONES Vec3 range_v1(const SegmentSet& s, const Vec3& p, int a, int b) {
  return sum_at_impl<CoreModel::kVatistas1>(s, p, a, b);
}
TELLTALE_CLONES Vec3 range_s(const SegmentSet& s, const Vec3& p, int a, int b) {
  return sum_at_impl<CoreModel::kSingular>(s, p, a, b);
}
TELLTALE_CLONES void normal_row_v1(const SegmentSet& s, const Vec3& p, const Vec3& n, double* o) {
  normal_row_impl<CoreModel::kVatistas1>(s, p, n, o);
}
TELLTALE_CLONES void normal_row_v2(const SegmentSet& s, const Vec3& p, const Vec3& n, double* o) {
  normal_row_impl<CoreModel::kVatistas2>(s, p, n, o);
}
TELLTALE_CLONES void normal_row_s(const SegmentSet& s, const Vec3& p, const Vec3& n, double* o) {
  normal_row_impl<CoreModel::kSingular>(s, p, n, o);
}

template <CoreModel M>
Vec3 sum_at(const SegmentSet& s, const Vec3& p) {
  if constexpr (M == CoreModel::kVatistas1)
    return sum_at_v1(s, p);
  else if constexpr (M == CoreModel::kVatistas2)
    return sum_at_v2(s, p);
  else
    return sum_at_s(s, p);
}

template <CoreModel M>
void normal_row(const SegmentSet& s, const Vec3& p, const Vec3& n, double* o) {
  if constexpr (M == CoreModel::kVatistas1)
    normal_row_v1(s, p, n, o);
  else if constexpr (M == CoreModel::kVatistas2)
    normal_row_v2(s, p, n, o);
  else
    normal_row_s(s, p, n, o);
}

template <CoreModel M>
void add_all(const SegmentSet& s, const std::vector<Vec3>& points, std::vector<Vec3>& velocity, int threads) {
  const int np = static_cast<int>(points.size());
  const int nt = team_size(threads);
  const CancellationToken* stop = active_cancel_token();  // the team does not share the thread_local
#pragma omp parallel for schedule(dynamic, 16) num_threads(nt) if (nt > 1 && np > 32)
  for (int i = 0; i < np; ++i) {
    if (stop != nullptr && stop->cancel_requested()) continue;  // the rest is dropped below
    velocity[static_cast<size_t>(i)] += sum_at<M>(s, points[static_cast<size_t>(i)]);
  }
  throw_if_cancelled("aero induced velocities (wake convection)");
}

double core_term(double core_radius_m, double length_m, CoreModel model) {
  const double d2 = core_radius_m * core_radius_m * length_m * length_m;
  switch (model) {
    case CoreModel::kVatistas1:
      return d2;
    case CoreModel::kVatistas2:
      return d2 * d2;
    case CoreModel::kSingular:
      return 0.0;
  }
  return 0.0;
}

}  // namespace

int team_size(int threads) {
  return threads > 0 ? threads : omp_get_max_threads();
}

void SegmentSet::clear() {
  for (auto* v : {&ax, &ay, &az, &bx, &by, &bz, &gamma, &core_term}) v->clear();
}

void SegmentSet::reserve(int n) {
  for (auto* v : {&ax, &ay, &az, &bx, &by, &bz, &gamma, &core_term}) v->reserve(static_cast<size_t>(n));
}

void SegmentSet::add(const Vec3& a, const Vec3& b, double gamma_m2ps, double core_radius_m, CoreModel model) {
  ax.push_back(a.x());
  ay.push_back(a.y());
  az.push_back(a.z());
  bx.push_back(b.x());
  by.push_back(b.y());
  bz.push_back(b.z());
  gamma.push_back(gamma_m2ps);
  core_term.push_back(aero::core_term(core_radius_m, (b - a).norm(), model));
}

void SegmentSet::append_mirror_images(int count) {
  reserve(size() + count);
  for (int k = 0; k < count; ++k) {
    const auto u = static_cast<size_t>(k);
    ax.push_back(ax[u]);
    ay.push_back(ay[u]);
    az.push_back(-az[u]);
    bx.push_back(bx[u]);
    by.push_back(by[u]);
    bz.push_back(-bz[u]);
    gamma.push_back(-gamma[u]);
    core_term.push_back(core_term[u]);
  }
}

void add_induced_velocity(const SegmentSet& s, CoreModel model, const std::vector<Vec3>& points,
                          std::vector<Vec3>& velocity, int threads) {
  if (s.size() == 0) return;
  switch (model) {
    case CoreModel::kVatistas1:
      add_all<CoreModel::kVatistas1>(s, points, velocity, threads);
      break;
    case CoreModel::kVatistas2:
      add_all<CoreModel::kVatistas2>(s, points, velocity, threads);
      break;
    case CoreModel::kSingular:
      add_all<CoreModel::kSingular>(s, points, velocity, threads);
      break;
  }
}

Vec3 induced_velocity(const SegmentSet& s, CoreModel model, const Vec3& p) {
  switch (model) {
    case CoreModel::kVatistas1:
      return sum_at<CoreModel::kVatistas1>(s, p);
    case CoreModel::kVatistas2:
      return sum_at<CoreModel::kVatistas2>(s, p);
    case CoreModel::kSingular:
      return sum_at<CoreModel::kSingular>(s, p);
  }
  return Vec3::Zero();
}

Vec3 induced_velocity_range(const SegmentSet& s, CoreModel model, const Vec3& p, int first, int last) {
  switch (model) {
    case CoreModel::kVatistas1:
      return range_v1(s, p, first, last);
    case CoreModel::kVatistas2:
      return range_v2(s, p, first, last);
    case CoreModel::kSingular:
      return range_s(s, p, first, last);
  }
  return Vec3::Zero();
}

double core_radius_m(const SegmentSet& s, int k, CoreModel model) {
  const double l2 = (s.bx[size_t(k)] - s.ax[size_t(k)]) * (s.bx[size_t(k)] - s.ax[size_t(k)]) +
                    (s.by[size_t(k)] - s.ay[size_t(k)]) * (s.by[size_t(k)] - s.ay[size_t(k)]) +
                    (s.bz[size_t(k)] - s.az[size_t(k)]) * (s.bz[size_t(k)] - s.az[size_t(k)]);
  if (l2 <= 0.0) return 0.0;
  const double t = s.core_term[size_t(k)];
  switch (model) {
    case CoreModel::kVatistas1:
      return std::sqrt(t / l2);
    case CoreModel::kVatistas2:
      return std::sqrt(std::sqrt(t) / l2);
    case CoreModel::kSingular:
      return 0.0;
  }
  return 0.0;
}

void normal_influence_row(const SegmentSet& s, CoreModel model, const Vec3& p, const Vec3& n, double* out) {
  switch (model) {
    case CoreModel::kVatistas1:
      normal_row<CoreModel::kVatistas1>(s, p, n, out);
      break;
    case CoreModel::kVatistas2:
      normal_row<CoreModel::kVatistas2>(s, p, n, out);
      break;
    case CoreModel::kSingular:
      normal_row<CoreModel::kSingular>(s, p, n, out);
      break;
  }
}

Vec3 segment_velocity(const Vec3& a, const Vec3& b, const Vec3& p, double core_radius_m, CoreModel model) {
  SegmentSet s;
  s.add(a, b, 1.0, core_radius_m, model);
  return induced_velocity(s, model, p);
}

}  // namespace telltale::aero
