// SPDX-License-Identifier: GPL-3.0-or-later
// Display units at the edge of the GUI (CONTRIBUTING.md: SI inside, user units only at the
// edges). Speeds are shown in knots or m/s by a preference kept in QSettings.
#pragma once
#include <QString>

namespace telltale::gui {

/// What a field measures; decides the display unit and the conversion.
enum class Quantity {
  kLength_m,
  kAngle_deg,
  kSpeed_mps,
  kRatio,  ///< dimensionless (camber ratio, fractions, exponents)
  kCount,  ///< integer
  kForce_N,
  kStiffness,  ///< EI [N m^2]
  kPercent,    ///< a fraction shown in % (a mould station's camber f/c and draft x/c)
  kAngle_rad,  ///< an angle kept in radians in the file (a mast's rotation), shown in degrees
};

enum class SpeedUnit { kKnots, kMetresPerSecond };

/// The speed-unit preference (QSettings "units/speed": "kn" or "m/s"; default kn).
SpeedUnit speed_unit_preference();
void set_speed_unit_preference(SpeedUnit unit);

/// Unit label shown beside a field ("m", "deg", "kn", "m/s", "N", ""), for the current preference.
QString unit_label(Quantity q);
/// SI value -> display value, and back (speeds by the preference, fractions in %, radians in deg).
double to_display(Quantity q, double value_si);
double from_display(Quantity q, double display_value);
/// Decimals a spin box shows for the quantity.
int display_decimals(Quantity q);

}  // namespace telltale::gui
