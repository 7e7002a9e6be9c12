// SPDX-License-Identifier: GPL-3.0-or-later
#include "coupling/case.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "coupling/case_table.h"
#include "structure/membrane_table.h"

namespace telltale::coupling {

std::string to_string(AnalysisKind k) {
  return opt::name_of(kAnalysisKindNames, k);
}

AnalysisKind analysis_kind_from_string(const std::string& s) {
  if (const auto k = opt::value_of(kAnalysisKindNames, s)) return *k;
  throw ValidationError(
      {"analysis = \"" + s + "\", violated constraint: one of \"aero\", \"structure\", \"coupled\""});
}

std::string to_string(FibreLayoutKind k) {
  return opt::name_of(kFibreLayoutKindNames, k);
}

std::string sail_name_problem(const std::string& name) {
  if (name.empty()) return "empty";
  if (name.size() > kMaxSailNameBytes) return std::to_string(name.size()) + " bytes long";
  for (const char ch : name) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) return "contains a control character (code " + std::to_string(c) + ")";
    if (c == '/' || c == '\\') return std::string("contains the path separator '") + ch + "'";
  }
  return {};
}

// A trim's camber scale multiplies every station's camber (trimmed_plan), so the deepest
// station times the scale must stay within the camber lines' limit
// (geometry::kMaxCamberRatio); otherwise the run would stop inside the geometry with a
// message that names no field of the project.
void check_camber_scale(const Case& c, size_t k, double scale, const std::string& field, Validator& v) {
  const auto& stations = c.sails[k].plan.stations;
  size_t deepest = 0;
  for (size_t i = 1; i < stations.size(); ++i)
    if (stations[i].camber_ratio > stations[deepest].camber_ratio) deepest = i;
  if (stations.empty() || !std::isfinite(scale) || scale < 0.0) return;  // the field's range says so
  const double camber = stations[deepest].camber_ratio;
  // A station over the limit by itself is the station's own refusal.
  if (!(camber > 0.0) || camber > geometry::kMaxCamberRatio || scale * camber <= geometry::kMaxCamberRatio)
    return;
  std::ostringstream os;
  os << field << " = " << scale << ", violated constraint: " << field
     << " <= " << geometry::kMaxCamberRatio / camber << " (sails[" << k << "].plan.stations[" << deepest
     << "].camber_ratio = " << camber << "; scaled it is " << 100.0 * scale * camber
     << " % of the chord, over the " << 100.0 * geometry::kMaxCamberRatio << " % camber limit)";
  v.require(false, os.str());
}

Validator SailCase::validate(const std::string& p) const {
  Validator v = plan.validate(p + "plan.");
  if (const std::string why = sail_name_problem(plan.name); !why.empty()) {
    std::string shown;
    for (const char ch : plan.name.substr(0, kMaxSailNameBytes)) {
      const auto c = static_cast<unsigned char>(ch);
      shown += c < 0x20 || c == 0x7f
                   ? "\\x" + std::string(1, "0123456789abcdef"[c >> 4]) + "0123456789abcdef"[c & 15]
                   : std::string(1, ch);
    }
    v.require(false, p + "name = \"" + shown + "\": " + why + ", violated constraint: 1 to " +
                         std::to_string(kMaxSailNameBytes) +
                         " printable characters, no line break, tab, '/' or '\\' (the name goes into "
                         "the result files)");
  }
  opt::check_fields(sail_grids_table(), *this, p + "grids.", v);
  opt::check_fields(structure::material_table(), membrane.material, p + "structure.material.", v);
  opt::check_fields(structure::membrane_table(), membrane, p + "structure.", v);
  for (size_t k = 0; k < battens.size(); ++k)
    opt::check_fields(batten_table(), battens[k], p + "structure.battens[" + std::to_string(k) + "].", v);
  for (size_t k = 1; k < battens.size(); ++k)
    v.require(battens[k].height_fraction > battens[k - 1].height_fraction,
              p + "battens: height_fraction must increase from one batten to the next");
  for (size_t k = 0; k < fibre_layouts.size(); ++k)
    opt::check_fields(fibre_layout_table(), fibre_layouts[k],
                      p + "structure.fibre_layouts[" + std::to_string(k) + "].", v);
  return v;
}

double PrescribedPressure::at(double u, double v) const {
  if (!tabulated) return uniform_Pa;
  const auto bracket = [](const std::vector<double>& t, double x, size_t& k, double& w) {
    if (t.size() == 1) {
      k = 0;
      w = 0;
      return;
    }
    x = std::clamp(x, t.front(), t.back());
    k = std::clamp<size_t>(static_cast<size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin()), 1,
                           t.size() - 1) -
        1;
    w = (x - t[k]) / (t[k + 1] - t[k]);
  };
  size_t iu = 0, iv = 0;
  double wu = 0, wv = 0;
  bracket(table_u, u, iu, wu);
  bracket(table_v, v, iv, wv);
  const auto val = [&](size_t a, size_t b) {
    return table_Pa[std::min(b, table_v.size() - 1)][std::min(a, table_u.size() - 1)];
  };
  return (1 - wv) * ((1 - wu) * val(iu, iv) + wu * val(iu + 1, iv)) +
         wv * ((1 - wu) * val(iu, iv + 1) + wu * val(iu + 1, iv + 1));
}

Validator PrescribedPressure::validate(const std::string& p) const {
  Validator v;
  if (!tabulated) {
    v.in_range(p + "uniform_Pa", uniform_Pa, -1e6, 1e6, " Pa");
    return v;
  }
  v.require(!table_u.empty() && !table_v.empty(), p + "table: u and v must not be empty");
  for (size_t k = 1; k < table_u.size(); ++k)
    v.require(table_u[k] > table_u[k - 1], p + "table.u must increase");
  for (size_t k = 1; k < table_v.size(); ++k)
    v.require(table_v[k] > table_v[k - 1], p + "table.v must increase");
  v.require(table_Pa.size() == table_v.size(), p + "table.pressure_Pa must have one row per v value");
  for (size_t r = 0; r < table_Pa.size(); ++r) {
    v.require(table_Pa[r].size() == table_u.size(),
              p + "table.pressure_Pa[" + std::to_string(r) + "] must have one value per u value");
    for (size_t c = 0; c < table_Pa[r].size(); ++c)
      v.in_range(p + "table.pressure_Pa[" + std::to_string(r) + "][" + std::to_string(c) + "]",
                 table_Pa[r][c], -1e6, 1e6, " Pa");
  }
  return v;
}

Validator CouplingOptions::validate(const std::string& p) const {
  Validator v;
  opt::check_fields(coupling_table(), *this, p, v);
  return v;
}

Validator Case::validate() const {
  Validator v;
  v.require(!sails.empty(), "sails: at least one sail is required");
  v.require(sails.size() <= 8,
            "sails has " + std::to_string(sails.size()) + " entries, violated constraint: size <= 8");
  for (size_t k = 0; k < sails.size(); ++k) v.merge(sails[k].validate("sails[" + std::to_string(k) + "]."));
  for (size_t k = 0; k < sails.size(); ++k)
    for (size_t m = 0; m < k; ++m)
      if (sails[k].plan.name == sails[m].plan.name) {
        v.require(false, "sails[" + std::to_string(k) + "].name = \"" + sails[k].plan.name +
                             "\", violated constraint: unique (sails[" + std::to_string(m) +
                             "] has the same name; the summary rows and shape files name each sail)");
        break;
      }
  v.require(trims.empty() || trims.size() == sails.size(),
            "trim.sails must have one entry per sail (or none)");
  for (size_t k = 0; k < trims.size(); ++k)
    opt::check_fields(sail_trim_table(), trims[k], "trim.sails[" + std::to_string(k) + "].", v);
  for (size_t k = 0; k < trims.size() && k < sails.size(); ++k)
    check_camber_scale(*this, k, trims[k].camber_scale, "trim.sails[" + std::to_string(k) + "].camber_scale",
                       v);
  v.merge(attitude.validate("trim."));
  if (kind != AnalysisKind::kStructureOnly) {
    v.merge(wind.validate("wind."));
    v.merge(aero.validate("aero."));
    if (mast) mast->validate(v);
    if (hull) hull->validate(v);
  } else {
    v.merge(pressure.validate("pressure."));
  }
  v.merge(coupling.validate("coupling."));
  v.merge(boundary_layer.validate("boundary_layer."));
  return v;
}

geometry::SailPlan trimmed_plan(const SailCase& sail, const SailTrim& trim) {
  geometry::SailPlan p = sail.plan;
  p.sheeting_angle_deg += trim.sheeting_delta_deg;
  for (auto& s : p.stations) {
    s.camber_ratio *= trim.camber_scale;
    s.twist_deg += trim.twist_delta_deg * s.height_fraction;  // linear in v: 0 at the foot
  }
  return p;
}

std::vector<structure::Fibre> expand_fibre_layout(const FibreLayout& l) {
  switch (l.kind) {
    case FibreLayoutKind::kCrossCut:
      return structure::cross_cut_layout(l.count, l.strength_N_each);
    case FibreLayoutKind::kRadial:
      return structure::radial_layout(l.corner, l.count, l.strength_N_each);
    case FibreLayoutKind::kString:
      return structure::string_layout(l.corner, l.count, l.strength_N_each, l.bow);
    case FibreLayoutKind::kTriRadial:
      return structure::tri_radial_layout(l.count, l.strength_N_each);
  }
  return {};
}

}  // namespace telltale::coupling
