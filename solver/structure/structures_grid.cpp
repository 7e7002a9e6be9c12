// SPDX-License-Identifier: GPL-3.0-or-later
#include "structure/structures_grid.h"

namespace telltale::structure {

Validator StructuresGridSpec::validate() const {
  Validator v;
  v.in_range("intervals_u", intervals_u, 1, 2000);
  v.in_range("intervals_v", intervals_v, 1, 2000);
  double prev = 0.0;
  for (size_t k = 0; k < batten_heights_v.size(); ++k) {
    const std::string f = "batten_heights_v[" + std::to_string(k) + "]";
    v.in_range(f, batten_heights_v[k], prev + 1e-9, 1.0 - 1e-9);
    prev = batten_heights_v[k];
  }
  v.require(static_cast<int>(batten_heights_v.size()) < intervals_v,
            "batten_heights_v has " + std::to_string(batten_heights_v.size()) +
                " battens, violated constraint: fewer than intervals_v = " + std::to_string(intervals_v));
  return v;
}

StructuresGrid build_structures_grid(const MouldSurfaceFn& surface, const StructuresGridSpec& spec) {
  spec.validate().throw_if_any();
  StructuresGrid out;
  out.params.u = spacing_values(spec.intervals_u, Spacing::kEqual);
  out.params.v = batten_aligned_values(spec.intervals_v, spec.batten_heights_v, out.batten_rows);
  const int ni = static_cast<int>(out.params.u.size()), nj = static_cast<int>(out.params.v.size());
  out.grid = StructuredGrid(ni, nj);
  Validator v;
  for (int j = 0; j < nj; ++j)
    for (int i = 0; i < ni; ++i) {
      const Vec3 p = surface(out.params.u[static_cast<size_t>(i)], out.params.v[static_cast<size_t>(j)]);
      if (!p.allFinite())
        v.require(false, "mould surface S(" + std::to_string(out.params.u[static_cast<size_t>(i)]) + ", " +
                             std::to_string(out.params.v[static_cast<size_t>(j)]) + ") is not finite");
      out.grid.at(i, j) = p;
    }
  v.throw_if_any();
  return out;
}

}  // namespace telltale::structure
