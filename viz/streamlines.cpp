// SPDX-License-Identifier: GPL-3.0-or-later
#include "viz/streamlines.h"

#include <algorithm>

#include "core/validation.h"

namespace telltale::viz {

std::vector<Streamline> face_streamlines(const StructuredGrid& grid, geometry::Face face,
                                         const std::vector<Vec3>& velocity,
                                         const StreamlineOptions& options) {
  Validator v;
  v.require(options.seed_rows >= 1,
            "seed_rows = " + std::to_string(options.seed_rows) + ", violated constraint: seed_rows >= 1");
  v.throw_if_any();
  const geometry::GridParameters index_fractions;  // the GUI draws grids without their mesh's (u, v)
  std::vector<Streamline> lines;
  for (double fraction : options.seed_chord_fractions) {
    // One slot per luff row, in row order; a row is retraced from further aft while its
    // line has no length.
    std::vector<geometry::FlowLine> rows(static_cast<std::size_t>(options.seed_rows));
    std::vector<int> open;
    for (int k = 0; k < options.seed_rows; ++k) open.push_back(k);
    for (double f = fraction; !open.empty() && f <= std::max(fraction, options.reseed_limit) + 1e-12;
         f += options.reseed_step) {
      std::vector<geometry::FlowSeed> seeds;
      for (int k : open) seeds.push_back({std::clamp(f, 0.0, 1.0), (k + 0.5) / options.seed_rows});
      std::vector<geometry::FlowLine> traced =
          geometry::trace_surface_flow(grid, index_fractions, face, velocity, seeds, options.trace);
      std::vector<int> still_open;
      for (std::size_t n = 0; n < open.size(); ++n) {
        if (traced[n].points_gff_m.size() >= 2)
          rows[static_cast<std::size_t>(open[n])] = std::move(traced[n]);
        else
          still_open.push_back(open[n]);
      }
      open = std::move(still_open);
      if (!(options.reseed_step > 0.0)) break;
    }
    for (const geometry::FlowLine& line : rows) {
      if (line.points_gff_m.size() < 2) continue;
      Streamline drawn;
      for (std::size_t p = 0; p < line.points_gff_m.size(); ++p)
        drawn.points_gff_m.push_back(line.points_gff_m[p] + options.offset_m * line.normal_gff[p]);
      drawn.speed_mps = line.speed_mps;
      lines.push_back(std::move(drawn));
    }
  }
  return lines;
}

}  // namespace telltale::viz
