// SPDX-License-Identifier: GPL-3.0-or-later
// A best-trim sail-force table (docs/theory.md §7): per true wind speed, CL, viscous and
// induced CD and the CE height against the apparent wind angle. Telltale's coupled runs
// will write it; the VPP reads it through the same SailForceSource as the ORC model.
#pragma once
#include <vector>

#include "core/validation.h"
#include "geometry/interp.h"
#include "vpp/sail_force_source.h"

namespace telltale::vpp {

struct SailTableRow {
  double awa_deg = 0.0;
  double cl = 0.0;
  double cd_viscous = 0.0;
  double cd_induced = 0.0;
  double ce_height_m = 0.0;
};

struct SailTableSlice {
  double tws_mps = 0.0;            ///< the slice's wind speed: true or apparent (SailTable::SliceWind)
  std::vector<SailTableRow> rows;  ///< awa_deg strictly increasing, >= 2 rows
};

/// Monotone cubic in AWA within a slice, linear in the wind speed between slices (end
/// slices held). The slices are keyed by the true wind speed, or by the apparent wind
/// speed (Telltale's best-trim table, best_trim.h: its runs are in the apparent wind).
/// Trim: flat scales CL and the induced drag by flat^2 (the ORC rule); reef is ignored.
class SailTable final : public SailForceSource {
 public:
  enum class SliceWind { kTrue, kApparent };
  SailTable(std::vector<SailTableSlice> slices, double area_m2, SliceWind key = SliceWind::kTrue);
  SailCoefficients coefficients(const OperatingPoint& op, const SailTrim& trim) const override;
  static Validator validate(const std::vector<SailTableSlice>& slices, double area_m2);

 private:
  struct Curves {
    double tws_mps;
    geometry::MonotoneCubic cl, cdv, cdi, ce;
  };
  SailCoefficients at_slice(const Curves& c, double awa_deg) const;
  std::vector<Curves> curves_;
  double area_m2_;
  SliceWind key_;
};

}  // namespace telltale::vpp
