// SPDX-License-Identifier: GPL-3.0-or-later
// Internal: the project-file spelling of every enum (one table per enum, used both ways).
#pragma once
#include <string>
#include <utility>
#include <vector>

#include "aero/options.h"
#include "coupling/case.h"
#include "geometry/mesh.h"
#include "geometry/sail.h"
#include "io/project.h"
#include "structure/layouts.h"
#include "structure/membrane.h"
#include "wind/wind.h"

namespace telltale::io::detail {

template <typename E>
using EnumNames = std::vector<std::pair<E, std::string>>;

template <typename E>
std::string name_of(const EnumNames<E>& names, E e) {
  for (const auto& [v, n] : names)
    if (v == e) return n;
  return names.front().second;
}

template <typename E>
std::vector<std::string> names_only(const EnumNames<E>& names) {
  std::vector<std::string> out;
  for (const auto& p : names) out.push_back(p.second);
  return out;
}

template <typename E>
E value_of(const EnumNames<E>& names, const std::string& s) {
  for (const auto& [v, n] : names)
    if (n == s) return v;
  return names.front().first;
}

inline const EnumNames<geometry::LuffInput> kLuffInput{
    {geometry::LuffInput::kHeadPoint, "head_point"},
    {geometry::LuffInput::kLengthAndRake, "length_and_rake"}};
inline const EnumNames<geometry::RoachShape> kRoachShape{{geometry::RoachShape::kParabolic, "parabolic"},
                                                         {geometry::RoachShape::kSine, "sine"}};
inline const EnumNames<geometry::CamberFamily> kCamberFamily{
    {geometry::CamberFamily::kNacaA08, "naca_a08"},
    {geometry::CamberFamily::kCircularArc, "circular_arc"},
    {geometry::CamberFamily::kParabolic, "parabolic"}};
inline const EnumNames<Spacing> kSpacing{
    {Spacing::kEqual, "equal"}, {Spacing::kFullCosine, "full_cosine"}, {Spacing::kHalfCosine, "half_cosine"}};
inline const EnumNames<structure::SailEdge> kSailEdge{{structure::SailEdge::kLuff, "luff"},
                                                      {structure::SailEdge::kLeech, "leech"},
                                                      {structure::SailEdge::kFoot, "foot"},
                                                      {structure::SailEdge::kHead, "head"}};
inline const EnumNames<structure::SailCorner> kSailCorner{{structure::SailCorner::kTack, "tack"},
                                                          {structure::SailCorner::kClew, "clew"},
                                                          {structure::SailCorner::kHead, "head"}};
inline const EnumNames<coupling::FibreLayoutKind> kFibreLayout{
    {coupling::FibreLayoutKind::kCrossCut, "cross_cut"},
    {coupling::FibreLayoutKind::kRadial, "radial"},
    {coupling::FibreLayoutKind::kString, "string"},
    {coupling::FibreLayoutKind::kTriRadial, "tri_radial"}};
inline const EnumNames<coupling::AnalysisKind> kAnalysis{
    {coupling::AnalysisKind::kCoupled, "coupled"},
    {coupling::AnalysisKind::kAero, "aero"},
    {coupling::AnalysisKind::kStructureOnly, "structure"}};
inline const EnumNames<wind::WindMode> kWindMode{{wind::WindMode::kTrueWind, "true_wind"},
                                                 {wind::WindMode::kApparentDirect, "apparent"}};
inline const EnumNames<wind::GradientKind> kGradient{{wind::GradientKind::kPowerLaw, "power_law"},
                                                     {wind::GradientKind::kUniform, "uniform"},
                                                     {wind::GradientKind::kLogLaw, "log_law"},
                                                     {wind::GradientKind::kTable, "table"}};
inline const EnumNames<aero::LatticeLayout> kLayout{
    {aero::LatticeLayout::kQuarterChordShift, "quarter_chord_shift"},
    {aero::LatticeLayout::kUnshifted, "unshifted"}};
inline const EnumNames<aero::CoreModel> kCore{{aero::CoreModel::kVatistas2, "vatistas2"},
                                              {aero::CoreModel::kVatistas1, "vatistas1"},
                                              {aero::CoreModel::kSingular, "singular"}};
inline const EnumNames<aero::LinearSolverPolicy> kLinear{{aero::LinearSolverPolicy::kAuto, "auto"},
                                                         {aero::LinearSolverPolicy::kDirectOnly, "direct"},
                                                         {aero::LinearSolverPolicy::kGmresOnly, "gmres"}};
inline const EnumNames<ShapeFormat> kShapeFormat{{ShapeFormat::kObj, "obj"},
                                                 {ShapeFormat::kStl, "stl"},
                                                 {ShapeFormat::kVtp, "vtp"},
                                                 {ShapeFormat::kStep, "step"},
                                                 {ShapeFormat::kIges, "iges"}};

}  // namespace telltale::io::detail
