// SPDX-License-Identifier: GPL-3.0-or-later
#include "vpp/boat_reader.h"

#include <memory>

#include "io/atomic_file.h"
#include "io/json_reader.h"

namespace telltale::vpp {
namespace {

using io::JsonReader;

Hull read_hull(JsonReader r) {
  Hull h;
  h.lwl_m = r.number("lwl_m", 1.0, 100.0, "m");
  h.bwl_m = r.number("bwl_m", 0.2, 30.0, "m");
  h.tc_m = r.number("tc_m", 0.02, 5.0, "m");
  h.volume_m3 = r.number("volume_m3", 1e-3, 1e5, "m^3");
  h.lcb_fraction = r.number("lcb_fraction", 0.3, 0.7, "");
  h.lcf_fraction = r.number("lcf_fraction", 0.3, 0.7, "");
  h.cp = r.number("cp", 0.3, 0.9, "");
  h.cm = r.number("cm", 0.3, 1.0, "");
  h.waterplane_area_m2 = r.number("waterplane_area_m2", 0.1, 5000.0, "m^2");
  h.wetted_area_m2 = r.number("wetted_area_m2", 0.0, 5000.0, "m^2", 0.0);
  return h;
}

Foil read_foil(JsonReader r, bool keel) {
  Foil f;
  f.span_m = r.number("span_m", 0.05, 10.0, "m");
  f.root_chord_m = r.number("root_chord_m", 0.05, 10.0, "m");
  f.tip_chord_m = r.number("tip_chord_m", 0.0, 10.0, "m");
  f.thickness_ratio = r.number("thickness_ratio", 0.02, 0.3, "", 0.12);
  if (keel) {
    f.volume_m3 = r.number("volume_m3", 1e-4, 1e3, "m^3");
    f.cb_depth_below_hull_m = r.number("cb_depth_below_hull_m", 0.0, 10.0, "m");
  }
  return f;
}

Rig read_rig(JsonReader r) {
  Rig g;
  g.p_m = r.number("p_m", 1.0, 80.0, "m");
  g.e_m = r.number("e_m", 0.3, 30.0, "m");
  g.i_m = r.number("i_m", 0.0, 80.0, "m");
  g.j_m = r.number("j_m", 0.0, 30.0, "m");
  g.bas_m = r.number("bas_m", 0.0, 10.0, "m");
  g.freeboard_m = r.number("freeboard_m", 0.1, 10.0, "m");
  g.main_area_m2 = r.number("main_area_m2", 0.1, 5000.0, "m^2");
  g.jib_area_m2 = r.number("jib_area_m2", 0.0, 5000.0, "m^2");
  g.roach = r.number("roach", -0.2, 2.0, "", 0.2);
  g.fractionality = r.number("fractionality", 0.5, 1.0, "", 1.0);
  g.overlap = r.number("overlap", 0.5, 2.0, "", 1.0);
  g.high_curves = r.choice("curves", {"high", "low"}, std::string("high")) == "high";
  g.windage_cda_m2 = r.number("windage_cda_m2", 0.0, 1000.0, "m^2", 0.0);
  return g;
}

Stability read_stability(JsonReader r) {
  Stability s;
  s.max_heel_deg = r.number("max_heel_deg", 5.0, 60.0, "deg", 30.0);
  if (r.has("gz_heel_deg") || r.has("gz_m")) {
    const auto heel = r.numbers("gz_heel_deg", 0.0, 90.0, "deg", 3, 100);
    const auto gz = r.numbers("gz_m", -1.0, 10.0, "m", 3, 100);
    if (heel.size() != gz.size())
      r.error_at("gz_m", "has " + std::to_string(gz.size()) + " values, gz_heel_deg has " +
                             std::to_string(heel.size()) + ": they must pair up");
    for (size_t k = 0; k < std::min(heel.size(), gz.size()); ++k) s.gz_deg_m.emplace_back(heel[k], gz[k]);
  } else {
    s.rm_per_deg_Nm = r.number("rm_per_deg_Nm", 1.0, 1e8, "N m/deg");
  }
  return s;
}

}  // namespace

Boat read_boat_fields(io::JsonReader& root) {
  Boat b;
  b.name = root.text("name", std::string());
  root.skip("notes");
  root.skip("sources");
  b.hull = read_hull(root.object("hull", true));
  b.keel = read_foil(root.object("keel", true), true);
  b.rudder = read_foil(root.object("rudder", true), false);
  b.rig = read_rig(root.object("rig", true));
  b.stability = read_stability(root.object("stability", true));
  b.clr_depth_m = root.number("clr_depth_m", 0.0, 20.0, "m", 0.0);
  return b;
}

BoatFile parse_boat(const std::string& json_text, const std::string& source_name) {
  const nlohmann::json doc = io::parse_json_text(json_text, source_name);
  auto diag = std::make_shared<io::Diagnostics>();
  BoatFile out;
  {
    JsonReader root(doc, "", diag);
    root.choice("format", {"telltale-vpp-boat"});
    root.integer("version", 1, 1);
    out.boat = read_boat_fields(root);
  }  // the readers report unread keys as they close
  Validator v;
  for (const auto& e : diag->errors) v.require(false, source_name + ": " + e);
  if (v.ok()) v.merge(validate(out.boat));
  v.throw_if_any();
  out.warnings = diag->warnings;
  for (const auto& w : dsyhs_range_warnings(out.boat)) out.warnings.push_back(w);
  return out;
}

BoatFile read_boat(const std::filesystem::path& path) {
  return parse_boat(io::read_file(path), path.string());
}

}  // namespace telltale::vpp
