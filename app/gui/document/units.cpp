// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/gui/document/units.h"

#include <QSettings>

#include "core/constants.h"
#include "wind/wind.h"

namespace telltale::gui {

namespace {
const char* kSpeedKey = "units/speed";
}

SpeedUnit speed_unit_preference() {
  return QSettings().value(QString::fromLatin1(kSpeedKey), QStringLiteral("kn")).toString() ==
                 QStringLiteral("m/s")
             ? SpeedUnit::kMetresPerSecond
             : SpeedUnit::kKnots;
}

void set_speed_unit_preference(SpeedUnit unit) {
  QSettings().setValue(QString::fromLatin1(kSpeedKey),
                       unit == SpeedUnit::kKnots ? QStringLiteral("kn") : QStringLiteral("m/s"));
}

QString unit_label(Quantity q) {
  switch (q) {
    case Quantity::kLength_m:
      return QStringLiteral("m");
    case Quantity::kAngle_deg:
      return QStringLiteral("deg");
    case Quantity::kSpeed_mps:
      return speed_unit_preference() == SpeedUnit::kKnots ? QStringLiteral("kn") : QStringLiteral("m/s");
    case Quantity::kForce_N:
      return QStringLiteral("N");
    case Quantity::kStiffness:
      return QStringLiteral("N m²");
    case Quantity::kPercent:
      return QStringLiteral("%");
    case Quantity::kAngle_rad:
      return QStringLiteral("deg");
    case Quantity::kRatio:
    case Quantity::kCount:
      return QString();
  }
  return QString();
}

double to_display(Quantity q, double si) {
  if (q == Quantity::kSpeed_mps && speed_unit_preference() == SpeedUnit::kKnots)
    return wind::mps_to_knots(si);
  if (q == Quantity::kPercent) return 100.0 * si;
  if (q == Quantity::kAngle_rad) return si / constants::kDegToRad;
  return si;
}

double from_display(Quantity q, double shown) {
  if (q == Quantity::kSpeed_mps && speed_unit_preference() == SpeedUnit::kKnots)
    return wind::knots_to_mps(shown);
  if (q == Quantity::kPercent) return shown / 100.0;
  if (q == Quantity::kAngle_rad) return shown * constants::kDegToRad;
  return shown;
}

int display_decimals(Quantity q) {
  switch (q) {
    case Quantity::kCount:
      return 0;
    case Quantity::kRatio:
      return 4;
    case Quantity::kForce_N:
    case Quantity::kStiffness:
      return 1;
    case Quantity::kPercent:
      return 2;  // 0.01 % of the chord
    case Quantity::kLength_m:
      return 4;  // 0.1 mm: a roughness length z0 is 2e-4 m
    default:
      return 3;
  }
}

}  // namespace telltale::gui
