// SPDX-License-Identifier: GPL-3.0-or-later
// Named camera views of a rig in the GFF (X downwind / astern, Y starboard, Z up;
// the course is along -X). Pure geometry, no VTK: the scene applies the pose.
#pragma once
#include <array>
#include <string_view>

#include "core/types.h"

namespace telltale::viz {

enum class ViewPreset { kFromLeeward, kFromAstern, kFromAbove, kFromWindward, kReset };

/// Axis-aligned bounds [m] of what the camera frames.
struct Bounds {
  Vec3 min_gff_m = Vec3::Zero();
  Vec3 max_gff_m = Vec3::Zero();
  Vec3 centre() const { return 0.5 * (min_gff_m + max_gff_m); }
  double diagonal_m() const { return (max_gff_m - min_gff_m).norm(); }
};

struct CameraPose {
  Vec3 position_gff_m;
  Vec3 focal_point_gff_m;
  Vec3 view_up;  ///< unit vector
};

/// Pose looking at the bounds' centre from the preset's direction. leeward_sign_y is
/// +1 or -1 (see leeward_sign_y()). Distance: 2.5 diagonals, refitted by the scene.
CameraPose camera_pose(ViewPreset preset, const Bounds& bounds, double leeward_sign_y);

/// Menu text, e.g. "From leeward".
std::string_view preset_name(ViewPreset preset);

/// Menu order (Ctrl+1..5); windward shows the white windward streamlines.
inline constexpr std::array<ViewPreset, 5> kAllPresets = {ViewPreset::kFromLeeward, ViewPreset::kFromAstern,
                                                          ViewPreset::kFromAbove, ViewPreset::kFromWindward,
                                                          ViewPreset::kReset};

}  // namespace telltale::viz
