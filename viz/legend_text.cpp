// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/legend_text.h"

#include <cstdio>

#include "viz/overlays.h"
#include "wind/wind.h"

namespace telltale::viz {

namespace {

std::string full_text(const OverlayContent& content, const OverlayVisibility& vis, double section_fraction) {
  std::string out;
  char line[160];
  if (vis.streamlines && !(content.streamlines_windward.empty() && content.streamlines_leeward.empty()))
    out += "Surface streamlines: white windward, black leeward\n";
  if (vis.streamlines && !(content.transition_lines.empty() && content.separation_lines.empty()))
    out += "Boundary layer: violet transition, pink separation\n";
  if (vis.ghost && !content.ghosts.empty()) out += "Mould: translucent ghost\n";
  if (vis.forces && !content.forces.empty()) {
    std::snprintf(line, sizeof line,
                  "Force arrows (red): %.3g m per kN%s;\n  yellow ball = centre of effort\n",
                  content.force_scale_m_per_N * 1e3, content.force_scale_fixed ? ", fixed for the run" : "");
    out += line;
    for (const auto& f : content.forces) {
      std::snprintf(line, sizeof line, "  %s: %.2f kN, CE at Z = %.2f m\n", f.sail.c_str(),
                    f.force_gff_N.norm() * 1e-3, f.centre_of_effort_gff_m.z());
      out += line;
    }
  }
  if (vis.wind && content.wind) {
    std::snprintf(
        line, sizeof line,
        "Apparent wind at the masthead (blue), %.1f m:\n  %.2f m/s = %.1f kn, %.1f deg from the course\n",
        content.wind->masthead_gff_m.z(), content.wind->speed_mps,
        wind::mps_to_knots(content.wind->speed_mps), content.wind->angle_deg);
    out += line;
  }
  if (vis.mast && !content.mast.empty() && !content.mast_note.empty()) out += content.mast_note + "\n";
  if (vis.flow && (!content.flow_lines.empty() || content.flow_slice)) {
    std::snprintf(line, sizeof line, "Off-body flow of step %d: %d streamlines%s, coloured by V / V_R\n",
                  content.flow_step, content.flow_lines.line_count(),
                  content.flow_slice ? " and a slice" : "");
    out += line;
    if (content.flow_slice) out += "  slice " + content.flow_slice_place + "\n";
  }
  if (section_fraction >= 0.0) {
    std::snprintf(line, sizeof line, "Section at %.0f%% of the luff (magenta)\n", section_fraction * 100.0);
    out += line;
  }
  return out;
}

// The same facts in fewer lines: the colour keys two to a line, the sails' forces two to a
// line, the wind in knots only, the mast and the ghost named without their drawing's details.
std::string compact_text(const OverlayContent& content, const OverlayVisibility& vis,
                         double section_fraction) {
  std::string out;
  char line[200];
  const bool streamlines =
      vis.streamlines && !(content.streamlines_windward.empty() && content.streamlines_leeward.empty());
  const bool layer =
      vis.streamlines && !(content.transition_lines.empty() && content.separation_lines.empty());
  if (streamlines) out += "Streamlines: white windward, black leeward\n";
  if (layer) out += "Boundary layer: violet transition, pink separation\n";
  std::string drawn;  // the ghost and the mast, one line
  if (vis.ghost && !content.ghosts.empty()) drawn += "ghost = mould";
  if (vis.mast && !content.mast.empty() && !content.mast_note.empty())
    drawn += std::string(drawn.empty() ? "" : ", ") + "dark tube = mast";
  if (!drawn.empty()) {
    drawn[0] = static_cast<char>(drawn[0] - 'a' + 'A');
    out += drawn + "\n";
  }
  if (vis.forces && !content.forces.empty()) {
    std::snprintf(line, sizeof line, "Forces (red): %.3g m per kN%s, ball = CE\n",
                  content.force_scale_m_per_N * 1e3, content.force_scale_fixed ? ", fixed" : "");
    out += line;
    for (size_t k = 0; k < content.forces.size(); ++k) {
      const auto& f = content.forces[k];
      std::snprintf(line, sizeof line, "%s%s %.2f kN, CE Z %.2f m", k % 2 == 0 ? "  " : "; ", f.sail.c_str(),
                    f.force_gff_N.norm() * 1e-3, f.centre_of_effort_gff_m.z());
      out += line;
      if (k % 2 == 1 || k + 1 == content.forces.size()) out += "\n";
    }
  }
  if (vis.wind && content.wind) {
    std::snprintf(line, sizeof line, "Apparent wind (blue) at %.1f m: %.1f kn, %.1f deg\n",
                  content.wind->masthead_gff_m.z(), wind::mps_to_knots(content.wind->speed_mps),
                  content.wind->angle_deg);
    out += line;
  }
  if (vis.flow && (!content.flow_lines.empty() || content.flow_slice)) {
    std::snprintf(line, sizeof line, "Off-body flow (step %d): colour = V / V_R\n", content.flow_step);
    out += line;
    if (content.flow_slice) out += "  slice " + content.flow_slice_place + "\n";
  }
  if (section_fraction >= 0.0) {
    std::snprintf(line, sizeof line, "Section at %.0f%% of the luff (magenta)\n", section_fraction * 100.0);
    out += line;
  }
  return out;
}

}  // namespace

std::string legend_text(const OverlayContent& content, const OverlayVisibility& vis,
                        double section_fraction) {
  if (!vis.legend) return {};
  std::string out = vis.full_legend ? full_text(content, vis, section_fraction)
                                    : compact_text(content, vis, section_fraction);
  if (!out.empty()) out.pop_back();
  return out;
}

}  // namespace telltale::viz
