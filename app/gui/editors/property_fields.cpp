// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/editors/property_fields.h"

#include <QObject>
#include <algorithm>
#include <cmath>
#include <type_traits>

#include "io/project_enums.h"

namespace telltale::gui {

namespace {

/// A field from a generic accessor `ref(project) -> member&` that works on const and
/// non-const projects alike; integers are rounded, enums are indices into `choices`.
template <typename Ref>
Field field(QString label, QString path, Quantity q, Ref ref, QStringList choices = {}) {
  Field f{std::move(label), std::move(path), q, std::move(choices), {}, {}};
  f.get = [ref](const io::Project& p) { return static_cast<double>(ref(p)); };
  f.set = [ref](io::Project& p, double v) {
    using T = std::remove_reference_t<decltype(ref(p))>;
    if constexpr (std::is_floating_point_v<T>)
      ref(p) = v;
    else if constexpr (std::is_enum_v<T>)
      ref(p) = static_cast<T>(static_cast<int>(std::lround(v)));
    else
      ref(p) = static_cast<T>(std::lround(v));
  };
  return f;
}

template <typename E>
QStringList choice_names(const io::detail::EnumNames<E>& names) {
  QStringList out;
  for (const auto& n : io::detail::names_only(names)) out << QString::fromStdString(n);
  return out;
}

/// Enum field whose combo index is the position in the io spelling table.
template <typename E, typename Ref>
Field enum_field(QString label, QString path, const io::detail::EnumNames<E>& names, Ref ref) {
  Field f{std::move(label), std::move(path), Quantity::kCount, choice_names(names), {}, {}};
  f.get = [ref, &names](const io::Project& p) {
    for (size_t k = 0; k < names.size(); ++k)
      if (names[k].first == ref(p)) return static_cast<double>(k);
    return 0.0;
  };
  f.set = [ref, &names](io::Project& p, double v) {
    const auto k =
        static_cast<size_t>(std::clamp<long>(std::lround(v), 0, static_cast<long>(names.size()) - 1));
    ref(p) = names[k].first;
  };
  return f;
}

QString sail_path(int k) {
  return QStringLiteral("sails[%1].").arg(k);
}

std::vector<Field> sail_fields(int k) {
  const QString s = sail_path(k) + QStringLiteral("plan.");
  auto plan = [k](auto& p) -> auto& {
    return p.analysis.sails[static_cast<size_t>(k)].plan;
  };
  auto sc = [k](auto& p) -> auto& {
    return p.analysis.sails[static_cast<size_t>(k)];
  };
  return {
      field(
          QObject::tr("Tack x"), s + "tack_gff_m.x",
          Quantity::kLength_m, [plan](auto& p) -> auto& { return plan(p).tack_gff_m.x(); }),
      field(
          QObject::tr("Tack z"), s + "tack_gff_m.z",
          Quantity::kLength_m, [plan](auto& p) -> auto& { return plan(p).tack_gff_m.z(); }),
      enum_field(
          QObject::tr("Luff input"), s + "luff_input",
          io::detail::kLuffInput, [plan](auto& p) -> auto& { return plan(p).luff_input; }),
      field(
          QObject::tr("Head x"), s + "head_gff_m.x",
          Quantity::kLength_m, [plan](auto& p) -> auto& { return plan(p).head_gff_m.x(); }),
      field(
          QObject::tr("Head z"), s + "head_gff_m.z",
          Quantity::kLength_m, [plan](auto& p) -> auto& { return plan(p).head_gff_m.z(); }),
      field(
          QObject::tr("Luff length"), s + "luff_length_m",
          Quantity::kLength_m, [plan](auto& p) -> auto& { return plan(p).luff_length_m; }),
      field(
          QObject::tr("Luff rake"), s + "luff_rake_deg",
          Quantity::kAngle_deg, [plan](auto& p) -> auto& { return plan(p).luff_rake_deg; }),
      field(
          QObject::tr("Luff curve"), s + "luff_curve_m",
          Quantity::kLength_m, [plan](auto& p) -> auto& { return plan(p).luff_curve_m; }),
      field(
          QObject::tr("Foot chord"), s + "foot_chord_m",
          Quantity::kLength_m, [plan](auto& p) -> auto& { return plan(p).foot_chord_m; }),
      field(
          QObject::tr("Head chord"), s + "head_chord_m",
          Quantity::kLength_m, [plan](auto& p) -> auto& { return plan(p).head_chord_m; }),
      field(
          QObject::tr("Roach"), s + "roach_m",
          Quantity::kLength_m, [plan](auto& p) -> auto& { return plan(p).roach_m; }),
      enum_field(
          QObject::tr("Roach shape"), s + "roach_shape",
          io::detail::kRoachShape, [plan](auto& p) -> auto& { return plan(p).roach_shape; }),
      field(
          QObject::tr("Sheeting angle"), s + "sheeting_angle_deg",
          Quantity::kAngle_deg, [plan](auto& p) -> auto& { return plan(p).sheeting_angle_deg; }),
      enum_field(
          QObject::tr("Camber family"), s + "camber_family",
          io::detail::kCamberFamily, [plan](auto& p) -> auto& { return plan(p).camber_family; }),
      field(
          QObject::tr("Aero chord panels"), sail_path(k) + "grids.aero_chord_panels",
          Quantity::kCount, [sc](auto& p) -> auto& { return sc(p).aero_chord_panels; }),
      field(
          QObject::tr("Aero span panels"), sail_path(k) + "grids.aero_span_panels",
          Quantity::kCount, [sc](auto& p) -> auto& { return sc(p).aero_span_panels; }),
  };
}

std::vector<Field> layout_fields(int k, int l) {
  const QString s = sail_path(k) + QStringLiteral("fibre_layouts[%1].").arg(l);
  auto lay = [ k, l ](auto& p) -> auto& {
    return p.analysis.sails[static_cast<size_t>(k)].fibre_layouts[static_cast<size_t>(l)];
  };
  return {
      enum_field(
          QObject::tr("Preset"), s + "kind",
          io::detail::kFibreLayout, [lay](auto& p) -> auto& { return lay(p).kind; }),
      enum_field(
          QObject::tr("Corner"), s + "corner",
          io::detail::kSailCorner, [lay](auto& p) -> auto& { return lay(p).corner; }),
      field(
          QObject::tr("Fibre count"), s + "count",
          Quantity::kCount, [lay](auto& p) -> auto& { return lay(p).count; }),
      field(
          QObject::tr("Strength each (AE)"), s + "strength_N_each",
          Quantity::kForce_N, [lay](auto& p) -> auto& { return lay(p).strength_N_each; }),
      field(
          QObject::tr("Bow (string)"), s + "bow",
          Quantity::kRatio, [lay](auto& p) -> auto& { return lay(p).bow; }),
  };
}

std::vector<Field> batten_fields(int k, int b) {
  const QString s = sail_path(k) + QStringLiteral("battens[%1].").arg(b);
  auto bat = [ k, b ](auto& p) -> auto& {
    return p.analysis.sails[static_cast<size_t>(k)].battens[static_cast<size_t>(b)];
  };
  return {
      field(
          QObject::tr("Height (luff fraction)"), s + "height_fraction",
          Quantity::kRatio, [bat](auto& p) -> auto& { return bat(p).height_fraction; }),
      field(
          QObject::tr("Length (chord fraction)"), s + "length_fraction",
          Quantity::kRatio, [bat](auto& p) -> auto& { return bat(p).length_fraction; }),
      field(
          QObject::tr("Bending stiffness EI"), s + "bending_stiffness_Nm2",
          Quantity::kStiffness, [bat](auto& p) -> auto& { return bat(p).bending_stiffness_Nm2; }),
      field(
          QObject::tr("End load"), s + "end_load_N",
          Quantity::kForce_N, [bat](auto& p) -> auto& { return bat(p).end_load_N; }),
  };
}

/// Switching to a table gradient with no table seeds it from the curve shown until now
/// (five heights up to 1.5 H), so the table is valid and its points can be dragged.
Field gradient_kind_field(Field f) {
  const auto set_kind = f.set;
  f.set = [set_kind](io::Project& p, double v) {
    wind::WindGradient before = p.analysis.wind.gradient;
    set_kind(p, v);
    auto& g = p.analysis.wind.gradient;
    if (g.kind != wind::GradientKind::kTable || !g.table.empty()) return;
    if (before.kind == wind::GradientKind::kTable) before.kind = wind::GradientKind::kUniform;
    const double H = p.analysis.wind.reference_height_m;
    for (double r : {0.1, 0.3, 0.6, 1.0, 1.5}) g.table.emplace_back(r * H, before.factor(r * H, H));
  };
  return f;
}

std::vector<Field> wind_fields() {
  auto w = [](auto& p) -> auto& {
    return p.analysis.wind;
  };
  const QString s = QStringLiteral("wind.");
  return {
      enum_field(
          QObject::tr("Mode"), s + "mode",
          io::detail::kWindMode, [w](auto& p) -> auto& { return w(p).mode; }),
      field(
          QObject::tr("True wind speed"), s + "true_wind_speed_mps",
          Quantity::kSpeed_mps, [w](auto& p) -> auto& { return w(p).true_wind_speed_mps; }),
      field(
          QObject::tr("Reference height"), s + "reference_height_m",
          Quantity::kLength_m, [w](auto& p) -> auto& { return w(p).reference_height_m; }),
      field(
          QObject::tr("True wind angle"), s + "true_wind_angle_deg",
          Quantity::kAngle_deg, [w](auto& p) -> auto& { return w(p).true_wind_angle_deg; }),
      field(
          QObject::tr("Boat speed"), s + "boat_speed_mps",
          Quantity::kSpeed_mps, [w](auto& p) -> auto& { return w(p).boat_speed_mps; }),
      gradient_kind_field(enum_field(
          QObject::tr("Gradient"), s + "gradient.kind",
          io::detail::kGradient, [w](auto& p) -> auto& { return w(p).gradient.kind; })),
      field(
          QObject::tr("Power-law exponent"), s + "gradient.power_exponent",
          Quantity::kRatio, [w](auto& p) -> auto& { return w(p).gradient.power_exponent; }),
      field(
          QObject::tr("Roughness z0"), s + "gradient.roughness_z0_m",
          Quantity::kLength_m, [w](auto& p) -> auto& { return w(p).gradient.roughness_z0_m; }),
      field(
          QObject::tr("Apparent angle"), s + "apparent_angle_deg",
          Quantity::kAngle_deg, [w](auto& p) -> auto& { return w(p).apparent_angle_deg; }),
      field(
          QObject::tr("Apparent speed"), s + "apparent_speed_mps",
          Quantity::kSpeed_mps, [w](auto& p) -> auto& { return w(p).apparent_speed_mps; }),
  };
}

std::vector<Field> trim_fields(int k) {
  const QString s = QStringLiteral("trim.sails[%1].").arg(k);
  auto num = [k](QString label, QString path, Quantity q, double coupling::SailTrim::*m) {
    Field f{std::move(label), std::move(path), q, {}, {}, {}};
    f.get = [k, m](const io::Project& p) { return trim_of(p, k).*m; };
    f.set = [k, m](io::Project& p, double v) { trim_of(p, k).*m = v; };
    return f;
  };
  auto att = [](auto& p) -> auto& {
    return p.analysis.attitude;
  };
  return {
      num(QObject::tr("Sheeting change"), s + "sheeting_delta_deg", Quantity::kAngle_deg,
          &coupling::SailTrim::sheeting_delta_deg),
      num(QObject::tr("Twist change"), s + "twist_delta_deg", Quantity::kAngle_deg,
          &coupling::SailTrim::twist_delta_deg),
      num(QObject::tr("Camber scale"), s + "camber_scale", Quantity::kRatio,
          &coupling::SailTrim::camber_scale),
      field(
          QObject::tr("Heel"), QStringLiteral("trim.heel_deg"),
          Quantity::kAngle_deg, [att](auto& p) -> auto& { return att(p).heel_deg; }),
      field(
          QObject::tr("Leeway"), QStringLiteral("trim.leeway_deg"),
          Quantity::kAngle_deg, [att](auto& p) -> auto& { return att(p).leeway_deg; }),
  };
}

std::vector<Field> solver_fields() {
  auto a = [](auto& p) -> auto& {
    return p.analysis.aero;
  };
  auto c = [](auto& p) -> auto& {
    return p.analysis.coupling;
  };
  return {
      enum_field(
          QObject::tr("Analysis"), QStringLiteral("analysis"), io::detail::kAnalysis,
          [](auto& p) -> auto& { return p.analysis.kind; }),
      field(
          QObject::tr("Wake row length (chords)"), QStringLiteral("aero.wake_row_chords"),
          Quantity::kRatio, [a](auto& p) -> auto& { return a(p).wake_row_chords; }),
      field(
          QObject::tr("Max wake rows"), QStringLiteral("aero.max_wake_rows"),
          Quantity::kCount, [a](auto& p) -> auto& { return a(p).max_wake_rows; }),
      field(
          QObject::tr("Aero force tolerance"), QStringLiteral("aero.force_tolerance"),
          Quantity::kRatio, [a](auto& p) -> auto& { return a(p).force_tolerance; }),
      field(
          QObject::tr("Relaxation start step"), QStringLiteral("coupling.relaxation_start_step"),
          Quantity::kCount, [c](auto& p) -> auto& { return c(p).relaxation_start_step; }),
      field(
          QObject::tr("Coupled steps"), QStringLiteral("coupling.max_steps"),
          Quantity::kCount, [c](auto& p) -> auto& { return c(p).max_steps; }),
      field(
          QObject::tr("Structural damping"), QStringLiteral("coupling.damping"),
          Quantity::kRatio, [c](auto& p) -> auto& { return c(p).damping; }),
      field(
          QObject::tr("Force tolerance"), QStringLiteral("coupling.force_tolerance_rel"),
          Quantity::kRatio, [c](auto& p) -> auto& { return c(p).force_tolerance_rel; }),
      field(
          QObject::tr("Shape tolerance"), QStringLiteral("coupling.shape_tolerance_rel"),
          Quantity::kRatio, [c](auto& p) -> auto& { return c(p).shape_tolerance_rel; }),
  };
}

bool sail_exists(const io::Project& p, int k) {
  return k >= 0 && k < static_cast<int>(p.analysis.sails.size());
}

}  // namespace

coupling::SailTrim& trim_of(io::Project& project, int sail) {
  auto& trims = project.analysis.trims;
  if (trims.size() < project.analysis.sails.size()) trims.resize(project.analysis.sails.size());
  return trims[static_cast<size_t>(sail)];
}

const coupling::SailTrim& trim_of(const io::Project& project, int sail) {
  static const coupling::SailTrim kNoChange;
  const auto& trims = project.analysis.trims;
  return sail >= 0 && sail < static_cast<int>(trims.size()) ? trims[static_cast<size_t>(sail)] : kNoChange;
}

std::vector<Field> fields_for(const ItemRef& item, const io::Project& p) {
  using K = ItemRef::Kind;
  switch (item.kind) {
    case K::kSail:
      return sail_exists(p, item.sail) ? sail_fields(item.sail) : std::vector<Field>{};
    case K::kTrim:
      return sail_exists(p, item.sail) ? trim_fields(item.sail) : std::vector<Field>{};
    case K::kFibreLayout:
      if (sail_exists(p, item.sail) && item.index >= 0 &&
          item.index <
              static_cast<int>(p.analysis.sails[static_cast<size_t>(item.sail)].fibre_layouts.size()))
        return layout_fields(item.sail, item.index);
      return {};
    case K::kBatten:
      if (sail_exists(p, item.sail) && item.index >= 0 &&
          item.index < static_cast<int>(p.analysis.sails[static_cast<size_t>(item.sail)].battens.size()))
        return batten_fields(item.sail, item.index);
      return {};
    case K::kWind:
      return wind_fields();
    case K::kSolver:
      return solver_fields();
    case K::kRig: {
      auto att = [](auto& pr) -> auto& {
        return pr.analysis.attitude;
      };
      return {field(
                  QObject::tr("Heel"), QStringLiteral("trim.heel_deg"),
                  Quantity::kAngle_deg, [att](auto& pr) -> auto& { return att(pr).heel_deg; }),
              field(
                  QObject::tr("Leeway"), QStringLiteral("trim.leeway_deg"),
                  Quantity::kAngle_deg, [att](auto& pr) -> auto& { return att(pr).leeway_deg; })};
    }
    default:
      return {};
  }
}

}  // namespace telltale::gui
