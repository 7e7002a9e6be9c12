// SPDX-License-Identifier: GPL-3.0-or-later
// The Runner's snapshot: the per-sail state for output and drawing.
#include <algorithm>

#include "coupling/detail/runner_impl.h"

namespace telltale::coupling {

std::string to_string(Phase p) {
  switch (p) {
    case Phase::kAero:
      return "aero";
    case Phase::kCoupled:
      return "coupled";
    case Phase::kStructure:
      return "structure";
  }
  return "aero";
}

Snapshot Runner::snapshot() const {
  const RunState& m = impl_->run;
  Snapshot s;
  if (!impl_->summary.history.empty()) s.record = impl_->summary.history.back();
  s.aero = m.last_aero;
  s.boundary_layers = m.layers;
  s.flow_survey = m.flow_survey;
  for (const auto& sm : m.sails) {
    SailState st;
    st.name = sm.name();
    st.component = sm.component();
    st.mould_aero = sm.mould_aero();
    st.flying_aero = sm.flying_aero();
    st.mould_structure = sm.structures_grid().grid;
    st.structure = sm.membrane().state(sm.loads());
    st.node_delta_cp = sm.node_delta_cp();
    st.node_pressure_Pa = sm.loads().pressure_Pa;
    const size_t n = st.mould_structure.points_gff_m.size();
    st.node_deflection_m.resize(n);
    for (size_t k = 0; k < n; ++k) st.node_deflection_m[k] = st.structure.displacement_gff_m[k].norm();
    st.node_strain.assign(n, 0.0);
    st.node_tension_N.assign(n, 0.0);
    for (const auto& cd : st.structure.cords)
      for (int node : {cd.node_a, cd.node_b}) {
        st.node_strain[static_cast<size_t>(node)] =
            std::max(st.node_strain[static_cast<size_t>(node)], cd.strain);
        st.node_tension_N[static_cast<size_t>(node)] =
            std::max(st.node_tension_N[static_cast<size_t>(node)], cd.tension_N);
      }
    s.sails.push_back(std::move(st));
  }
  return s;
}

}  // namespace telltale::coupling
