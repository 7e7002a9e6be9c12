// SPDX-License-Identifier: GPL-3.0-or-later
// Straight vortex segments (Biot-Savart) in structure-of-arrays form: the hot path of
// the lattice (influence matrix, wake-induced velocities, convection, forces).
#pragma once
#include <Eigen/Geometry>  // cross products
#include <vector>

#include "aero/options.h"
#include "core/types.h"

namespace telltale::aero {

/// A set of straight vortex segments A -> B with circulation gamma [m^2/s] and a core.
struct SegmentSet {
  std::vector<double> ax, ay, az, bx, by, bz;
  std::vector<double> gamma;      ///< circulation, right-handed about A -> B
  std::vector<double> core_term;  ///< (delta |B-A|)^2 (Vatistas 1) or ^4 (Vatistas 2), 0 if singular

  int size() const { return static_cast<int>(gamma.size()); }
  void clear();
  void reserve(int n);
  /// Adds one segment; core_radius_m is the core delta of the chosen model.
  void add(const Vec3& a, const Vec3& b, double gamma_m2ps, double core_radius_m, CoreModel model);
  /// Appends the mirror images in Z = 0 of segments [0, count): reflected ends, -gamma
  /// (the image that cancels the normal velocity on the plane).
  void append_mirror_images(int count);
};

/// Velocity at points induced by all segments [m/s], ADDED to `velocity`. OpenMP over
/// points (threads: 0 = default), SIMD over segments.
void add_induced_velocity(const SegmentSet& segments, CoreModel model, const std::vector<Vec3>& points,
                          std::vector<Vec3>& velocity, int threads);

/// Velocity at one point induced by all segments [m/s].
Vec3 induced_velocity(const SegmentSet& segments, CoreModel model, const Vec3& point);

/// Velocity at one point induced by segments [first, last) [m/s].
Vec3 induced_velocity_range(const SegmentSet& segments, CoreModel model, const Vec3& point, int first,
                            int last);

/// The core radius delta [m] of segment k (from its core term and length).
double core_radius_m(const SegmentSet& segments, int k, CoreModel model);

/// For one point and direction n: out[k] = gamma_k * n . v_k(point) for unit circulation,
/// i.e. the normal velocity each segment induces per unit of its own gamma factor.
void normal_influence_row(const SegmentSet& segments, CoreModel model, const Vec3& point, const Vec3& n,
                          double* out);

/// OpenMP team size for an Options::threads value (0 = the OpenMP default).
int team_size(int threads);

/// Velocity of one segment with unit circulation (reference implementation for tests).
Vec3 segment_velocity(const Vec3& a, const Vec3& b, const Vec3& p, double core_radius_m, CoreModel model);

}  // namespace telltale::aero
