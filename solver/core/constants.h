// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
namespace telltale::constants {
inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kRhoAir_kgm3 = 1.225;  // docs/theory.md §1
inline constexpr double kNuAir_m2s = 1.5e-5;   // docs/theory.md §1
inline constexpr double kGravity_ms2 = 9.80665;
inline constexpr double kRhoWater_kgm3 = 1000.0;  // for "mm of water" pressures
inline constexpr double kDegToRad = kPi / 180.0;
}  // namespace telltale::constants
