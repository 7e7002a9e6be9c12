// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/editors/property_fields.h"

#include <QComboBox>
#include <QObject>
#include <QRegularExpression>
#include <QSignalBlocker>
#include <QStringList>
#include <algorithm>
#include <cmath>

#include "aero/options_table.h"
#include "bodies/options_table.h"
#include "coupling/case_table.h"
#include "geometry/sail_table.h"
#include "io/project_fields.h"
#include "wind/wind_table.h"

namespace telltale::gui {

namespace {

template <typename S>
Quantity quantity_of(const opt::Field<S>& e) {
  if (e.is_integral()) return Quantity::kCount;
  if (e.unit == "m") return Quantity::kLength_m;
  if (e.unit == "deg") return Quantity::kAngle_deg;
  if (e.unit == "rad") return Quantity::kAngle_rad;  // shown and edited in degrees
  if (e.unit == "m/s") return Quantity::kSpeed_mps;
  if (e.unit == "N") return Quantity::kForce_N;
  if (e.unit == "N m^2") return Quantity::kStiffness;
  return Quantity::kRatio;
}

template <typename S>
Field describe(const opt::Field<S>& e, const QString& path) {
  Field f;
  f.label = QObject::tr(e.label.c_str());
  f.path = path;
  f.quantity = quantity_of(e);
  for (const auto& c : e.choices) f.choices << QString::fromStdString(c);
  f.unit = QString::fromStdString(e.unit);
  f.lo = e.lo;
  f.hi = e.hi;
  f.tooltip = QStringLiteral("%1\n%2").arg(QString::fromStdString(e.help), path);
  if (e.choices.empty()) f.tooltip += QStringLiteral(": ") + range_text(f);  // in the unit the field shows
  return f;
}

/// The field `key` of `table` on the struct `ref(project)` (a generic lambda serving const
/// and non-const projects alike).
template <typename S, typename Ref>
Field field(const opt::Table<S>& table, const std::string& key, const QString& prefix, Ref ref) {
  const opt::Field<S>* e = opt::find(table, key);
  Q_ASSERT(e != nullptr);
  Field f = describe(*e, prefix + QString::fromStdString(key));
  f.get = [e, ref](const io::Project& p) { return e->get(ref(p)).value_or(0.0); };
  f.set = [e, ref](io::Project& p, double v) { e->set(ref(p), v); };
  return f;
}

/// Component `c` (0 x, 1 y, 2 z) of a [x, y, z] field.
template <typename S, typename Ref>
Field component(const opt::Table<S>& table, const std::string& key, int c, const QString& label,
                const QString& prefix, Ref ref) {
  const opt::Field<S>* e = opt::find(table, key);
  Q_ASSERT(e != nullptr);
  Field f = describe(*e, prefix + QString::fromStdString(key) + QLatin1Char('.') + QLatin1Char("xyz"[c]));
  f.label = label;
  f.get = [e, ref, c](const io::Project& p) { return e->get_vec(ref(p))[c]; };
  f.set = [e, ref, c](io::Project& p, double v) {
    Vec3 x = e->get_vec(ref(p));
    x[c] = v;
    e->set_vec(ref(p), x);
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
  const auto& t = geometry::sail_plan_table();
  const auto& g = coupling::sail_grids_table();
  const QString grids = sail_path(k) + QStringLiteral("grids.");
  return {
      component(t, "tack_gff_m", 0, QObject::tr("Tack x"), s, plan),
      component(t, "tack_gff_m", 2, QObject::tr("Tack z"), s, plan),
      field(t, "luff_input", s, plan),
      component(t, "head_gff_m", 0, QObject::tr("Head x"), s, plan),
      component(t, "head_gff_m", 2, QObject::tr("Head z"), s, plan),
      field(t, "luff_length_m", s, plan),
      field(t, "luff_rake_deg", s, plan),
      field(t, "luff_curve_m", s, plan),
      field(t, "foot_chord_m", s, plan),
      field(t, "head_chord_m", s, plan),
      field(t, "roach_m", s, plan),
      field(t, "roach_shape", s, plan),
      field(t, "sheeting_angle_deg", s, plan),
      field(t, "camber_family", s, plan),
      field(g, "aero_chord_panels", grids, sc),
      field(g, "aero_span_panels", grids, sc),
  };
}

/// Every field of `table`, in table order.
template <typename S, typename Ref>
std::vector<Field> all_fields(const opt::Table<S>& table, const QString& prefix, Ref ref) {
  std::vector<Field> out;
  for (const auto& e : table) out.push_back(field(table, e.key, prefix, ref));
  return out;
}

std::vector<Field> layout_fields(int k, int l) {
  auto lay = [ k, l ](auto& p) -> auto& {
    return p.analysis.sails[static_cast<size_t>(k)].fibre_layouts[static_cast<size_t>(l)];
  };
  return all_fields(coupling::fibre_layout_table(),
                    sail_path(k) + QStringLiteral("fibre_layouts[%1].").arg(l), lay);
}

std::vector<Field> batten_fields(int k, int b) {
  auto bat = [ k, b ](auto& p) -> auto& {
    return p.analysis.sails[static_cast<size_t>(k)].battens[static_cast<size_t>(b)];
  };
  return all_fields(coupling::batten_table(), sail_path(k) + QStringLiteral("battens[%1].").arg(b), bat);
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
  auto g = [](auto& p) -> auto& {
    return p.analysis.wind.gradient;
  };
  const auto& t = wind::wind_table();
  const auto& gt = wind::gradient_table();
  const QString s = QStringLiteral("wind.");
  const QString gs = QStringLiteral("wind.gradient.");
  auto true_wind = [](const io::Project& p) { return p.analysis.wind.mode == wind::WindMode::kTrueWind; };
  auto apparent = [](const io::Project& p) {
    return p.analysis.wind.mode == wind::WindMode::kApparentDirect;
  };
  std::vector<Field> out = {
      field(t, "mode", s, w),
      field(t, "true_wind_speed_mps", s, w),
      field(t, "reference_height_m", s, w),
      field(t, "true_wind_angle_deg", s, w),
      field(t, "boat_speed_mps", s, w),
      gradient_kind_field(field(gt, "kind", gs, g)),
      field(gt, "power_exponent", gs, g),
      field(gt, "roughness_z0_m", gs, g),
      field(t, "apparent_angle_deg", s, w),
      field(t, "apparent_speed_mps", s, w),
  };
  for (std::size_t k = 1; k < out.size(); ++k) {
    const bool direct = k >= out.size() - 2;
    out[k].used = direct ? std::function<bool(const io::Project&)>(apparent)
                         : std::function<bool(const io::Project&)>(true_wind);
    out[k].unused_note = direct ? QObject::tr(
                                      "Not used: the wind mode is true wind (the apparent wind is "
                                      "computed from the true wind; see the Wind editor's plot).")
                                : QObject::tr("Not used: the wind mode gives the apparent wind directly.");
  }
  return out;
}

std::vector<Field> attitude_fields() {
  auto att = [](auto& p) -> auto& {
    return p.analysis.attitude;
  };
  return all_fields(geometry::rig_attitude_table(), QStringLiteral("trim."), att);
}

std::vector<Field> trim_fields(int k) {
  const auto& t = coupling::sail_trim_table();
  const QString s = QStringLiteral("trim.sails[%1].").arg(k);
  std::vector<Field> out;
  for (const auto& e : t) {
    Field f = describe(e, s + QString::fromStdString(e.key));
    const auto* entry = &e;
    f.get = [k, entry](const io::Project& p) { return entry->get(trim_of(p, k)).value_or(0.0); };
    f.set = [k, entry](io::Project& p, double v) { entry->set(trim_of(p, k), v); };
    out.push_back(f);
  }
  for (auto& f : attitude_fields()) out.push_back(f);
  return out;
}

std::vector<Field> solver_fields() {
  auto a = [](auto& p) -> auto& {
    return p.analysis.aero;
  };
  auto c = [](auto& p) -> auto& {
    return p.analysis.coupling;
  };
  auto analysis = [](auto& p) -> auto& {
    return p.analysis;
  };
  const auto& at = aero::options_table();
  const auto& ct = coupling::coupling_table();
  const QString as = QStringLiteral("aero.");
  const QString cs = QStringLiteral("coupling.");
  return {
      field(coupling::case_table(), "analysis", QString(), analysis),
      field(at, "mode", as, a),
      field(at, "reference_area", as, a),
      field(at, "wake_row_chords", as, a),
      field(at, "max_wake_rows", as, a),
      field(at, "force_tolerance", as, a),
      field(at, "flow_survey_every_steps", as, a),
      field(at, "flow_survey_seeds_per_height", as, a),
      field(at, "flow_survey_slice_height_fraction", as, a),
      field(ct, "relaxation_start_step", cs, c),
      field(ct, "max_steps", cs, c),
      field(ct, "damping", cs, c),
      field(ct, "force_tolerance_rel", cs, c),
      field(ct, "shape_tolerance_rel", cs, c),
  };
}

/// Every field of a body's table, a [x, y, z] field as its three components.
template <typename S, typename Ref>
std::vector<Field> body_fields(const opt::Table<S>& table, const QString& prefix, Ref ref) {
  std::vector<Field> out;
  for (const auto& e : table) {
    if (e.type != opt::Type::kVec3) {
      out.push_back(field(table, e.key, prefix, ref));
      continue;
    }
    for (int c = 0; c < 3; ++c)
      out.push_back(component(
          table, e.key, c,
          QStringLiteral("%1 %2").arg(QObject::tr(e.label.c_str())).arg(QLatin1Char("xyz"[c])), prefix, ref));
  }
  return out;
}

std::vector<Field> mast_fields() {
  auto m = [](auto& p) -> auto& {
    return *p.analysis.mast;
  };
  return body_fields(bodies::mast_table(), QStringLiteral("mast."), m);
}

std::vector<Field> hull_fields() {
  auto h = [](auto& p) -> auto& {
    return *p.analysis.hull;
  };
  return body_fields(bodies::hull_table(), QStringLiteral("hull."), h);
}

bool sail_exists(const io::Project& p, int k) {
  return k >= 0 && k < static_cast<int>(p.analysis.sails.size());
}

// The unit the field shows (its display unit, else the table's), with a leading space.
QString shown_unit(const Field& f) {
  const QString u = unit_label(f.quantity).isEmpty() ? f.unit : unit_label(f.quantity);
  return u.isEmpty() ? QString() : QLatin1Char(' ') + u;
}

QString shown_number(const Field& f, double si) {
  return QString::fromStdString(io::doc_number(to_display(f.quantity, si)));
}

}  // namespace

QString range_text(const Field& f) {
  if (!f.choices.isEmpty()) return {};
  const QString u = shown_unit(f);
  return QStringLiteral("%1%3 .. %2%3").arg(shown_number(f, f.lo), shown_number(f, f.hi), u);
}

std::vector<Field> mould_station_fields(int sail, int station) {
  auto st = [ sail, station ](auto& p) -> auto& {
    return p.analysis.sails[static_cast<size_t>(sail)].plan.stations[static_cast<size_t>(station)];
  };
  std::vector<Field> out =
      all_fields(geometry::mould_station_table(),
                 sail_path(sail) + QStringLiteral("plan.stations[%1].").arg(station), st);
  // A designer reads a section's camber and draft in % of the chord (Sailcut, the stripes).
  for (Field& f : out) {
    if (f.path.endsWith(QStringLiteral(".camber_ratio")) ||
        f.path.endsWith(QStringLiteral(".draft_fraction"))) {
      f.quantity = Quantity::kPercent;
      f.tooltip =
          f.tooltip.left(f.tooltip.lastIndexOf(QStringLiteral(": "))) + QStringLiteral(": ") + range_text(f);
    }
  }
  return out;
}

namespace {

// The field a path in a validator's message names: the exact path, or, for a path relative
// to the refused field's parent ("stations[0].height_fraction" in a rule on
// "sails[0].plan.stations[1].height_fraction"), the field under that parent.
const Field* field_named(const std::vector<Field>& all, const QString& path, const QString& context) {
  for (const Field& f : all)
    if (f.path == path) return &f;
  for (qsizetype cut = context.lastIndexOf(QLatin1Char('.')); cut > 0;
       cut = context.lastIndexOf(QLatin1Char('.'), cut - 1)) {
    const QString full = context.left(cut + 1) + path;
    for (const Field& f : all)
      if (f.path == full) return &f;
  }
  return nullptr;
}

// A validator's message with every field path in it worded as the user sees the field: its
// label, and a value after it ("path = 0.5 m") in the display unit.
QString worded(const std::vector<Field>& all, const QString& text, const QString& context) {
  static const QRegularExpression token(QStringLiteral(
      R"(([A-Za-z_][A-Za-z0-9_]*(?:\[\d+\])?(?:\.[A-Za-z_][A-Za-z0-9_]*(?:\[\d+\])?)+)( = (-?[0-9.]+(?:[eE][-+]?[0-9]+)?)( ?[A-Za-z/^0-9]+)?)?)"));
  QString out;
  qsizetype at = 0;
  for (auto it = token.globalMatch(text); it.hasNext();) {
    const QRegularExpressionMatch m = it.next();
    const Field* f = field_named(all, m.captured(1), context);
    if (f == nullptr) continue;
    out += text.mid(at, m.capturedStart() - at);
    out += f->label;
    if (m.capturedLength(2) > 0) {
      bool ok = false;
      const double si = m.captured(3).toDouble(&ok);
      const QString unit = m.captured(4).trimmed();
      if (ok && f->choices.isEmpty() && (unit.isEmpty() || unit == f->unit))
        out += QStringLiteral(" = ") + shown_number(*f, si) + shown_unit(*f);
      else
        out += m.captured(2);
    }
    at = m.capturedEnd();
  }
  return out + text.mid(at);
}

}  // namespace

QString refusal_text(const Field& f, double si, const QString& reason) {
  const QString u = shown_unit(f);
  QString value;
  if (!f.choices.isEmpty()) {
    const auto k = static_cast<qsizetype>(si);
    value = k >= 0 && k < f.choices.size() ? f.choices[k] : QString::number(si);
  } else {
    value = shown_number(f, si) + u;
  }
  const QString head = QStringLiteral("%1 = %2 (%3)").arg(f.label, value, f.path);
  if (f.choices.isEmpty() && f.lo < f.hi && !(si >= f.lo && si <= f.hi))  // NaN too
    return QStringLiteral("%1, violated limit: %2%4 <= %3 <= %5%4")
        .arg(head, shown_number(f, f.lo), f.label, u, shown_number(f, f.hi));
  return QStringLiteral("%1: %2").arg(head, reason);  // within its range: a rule across fields
}

void set_sail_names(QComboBox* box, const std::vector<coupling::SailCase>& sails) {
  QStringList names;
  for (const auto& s : sails) names << QString::fromStdString(s.plan.name);
  QStringList shown;
  for (int i = 0; i < box->count(); ++i) shown << box->itemText(i);
  if (shown == names) return;
  const QSignalBlocker block(box);
  const int keep = box->currentIndex();
  box->clear();
  box->addItems(names);
  if (keep >= 0 && keep < box->count()) box->setCurrentIndex(keep);
}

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
    case K::kRig:
      return attitude_fields();
    case K::kMast:
      return p.analysis.mast ? mast_fields() : std::vector<Field>{};
    case K::kHull:
      return p.analysis.hull ? hull_fields() : std::vector<Field>{};
    default:
      return {};
  }
}

QString readable_refusal(const io::Project& p, const QString& reason) {
  using K = ItemRef::Kind;
  std::vector<Field> all;
  auto add = [&](const ItemRef& item) {
    for (Field& f : fields_for(item, p)) all.push_back(std::move(f));
  };
  for (K kind : {K::kWind, K::kSolver, K::kRig, K::kMast, K::kHull}) add({kind});
  for (int k = 0; k < static_cast<int>(p.analysis.sails.size()); ++k) {
    add({K::kSail, k});
    add({K::kTrim, k});
    const auto& sail = p.analysis.sails[static_cast<size_t>(k)];
    for (int i = 0; i < static_cast<int>(sail.fibre_layouts.size()); ++i) add({K::kFibreLayout, k, i});
    for (int i = 0; i < static_cast<int>(sail.battens.size()); ++i) add({K::kBatten, k, i});
    for (int i = 0; i < static_cast<int>(sail.plan.stations.size()); ++i)
      for (Field& f : mould_station_fields(k, i)) {
        // The Mould table's row number: "Station 2 camber", so a rule between two stations
        // says which is which.
        f.label = QObject::tr("Station %1 %2").arg(i + 1).arg(f.label.toLower());
        all.push_back(std::move(f));
      }
  }
  QStringList out;
  for (const QString& line : reason.split(QLatin1Char('\n'))) {
    const qsizetype eq = line.indexOf(QStringLiteral(" = "));
    const QString path = eq > 0 ? line.left(eq) : QString();
    const auto f = std::find_if(all.begin(), all.end(), [&](const Field& x) { return x.path == path; });
    if (f == all.end()) {
      out << worded(all, line, path);
      continue;
    }
    // The value as the validator wrote it (SI, then its unit or the constraint).
    QString number = line.mid(eq + 3);
    if (const qsizetype end = number.indexOf(QRegularExpression(QStringLiteral("[ ,]"))); end >= 0)
      number.truncate(end);
    bool ok = false;
    const double si = number.toDouble(&ok);
    // A rule across fields: its wording after "path = value unit, " in the fields' labels and units.
    QString rule = line;
    if (const qsizetype comma = line.indexOf(QStringLiteral(", ")); comma > eq) rule = line.mid(comma + 2);
    rule = worded(all, rule, path);
    out << (ok && f->choices.isEmpty() ? refusal_text(*f, si, rule) : f->label + QStringLiteral(": ") + rule);
  }
  return out.join(QLatin1Char('\n'));
}

QString refusal_message(const io::Project& project, const QString& error, const Field* edited, double si) {
  const QString readable = readable_refusal(project, error);
  // The edited field's own line is already worded; a rule elsewhere gets the field first.
  const bool names_it = edited == nullptr || error.contains(edited->path + QStringLiteral(" = "));
  return QObject::tr("Refused: %1").arg(names_it ? readable : refusal_text(*edited, si, readable));
}

}  // namespace telltale::gui
