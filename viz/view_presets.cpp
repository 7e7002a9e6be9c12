// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/view_presets.h"

#include <algorithm>

namespace telltale::viz {

namespace {

// Unit vector from the focal point towards the camera.
Vec3 view_direction(ViewPreset preset, double leeward_sign_y) {
  const double side = leeward_sign_y < 0.0 ? -1.0 : 1.0;
  switch (preset) {
    case ViewPreset::kFromLeeward:
      return Vec3(0.0, side, 0.0);
    case ViewPreset::kFromAstern:
      return Vec3(1.0, 0.0, 0.0);  // the bow points to -X, astern is +X
    case ViewPreset::kFromAbove:
      return Vec3(0.0, 0.0, 1.0);
    case ViewPreset::kFromWindward:
      return Vec3(0.0, -side, 0.0);
    case ViewPreset::kReset:
      break;
  }
  // The home view: from leeward, a little aft and above, so the camber shows.
  return Vec3(0.3, side, 0.3).normalized();
}

}  // namespace

CameraPose camera_pose(ViewPreset preset, const Bounds& bounds, double leeward_sign_y) {
  const Vec3 dir = view_direction(preset, leeward_sign_y);
  const double distance = 2.5 * std::max(bounds.diagonal_m(), 1e-3);
  CameraPose pose;
  pose.focal_point_gff_m = bounds.centre();
  pose.position_gff_m = pose.focal_point_gff_m + distance * dir;
  // Looking down, put the bow (-X) at the top of the screen; otherwise Z is up.
  pose.view_up = preset == ViewPreset::kFromAbove ? Vec3(-1.0, 0.0, 0.0) : Vec3(0.0, 0.0, 1.0);
  return pose;
}

std::string_view preset_name(ViewPreset preset) {
  switch (preset) {
    case ViewPreset::kFromLeeward:
      return "From leeward";
    case ViewPreset::kFromAstern:
      return "From astern";
    case ViewPreset::kFromAbove:
      return "From above";
    case ViewPreset::kFromWindward:
      return "From windward";
    case ViewPreset::kReset:
      return "Reset view";
  }
  return "?";
}

}  // namespace telltale::viz
