// SPDX-License-Identifier: GPL-3.0-or-later
#include "aero/configuration.h"

#include <utility>

#include "core/validation.h"

namespace telltale::aero {

ComponentId Configuration::add_lifting_surface(std::string name, StructuredGrid grid) {
  Validator v;
  v.require(body_count() == 0, "aero.components[" + std::to_string(components_.size()) + "] (" + name +
                                   "): a lifting surface after a body, violated constraint: every "
                                   "lifting surface before the first body");
  v.throw_if_any();
  const ComponentId id(static_cast<int>(components_.size()));
  components_.push_back({id, ComponentKind::kLiftingSurface, std::move(name), std::move(grid), {}});
  return id;
}

ComponentId Configuration::add_body(std::string name, bodies::BodyMesh mesh) {
  const ComponentId id(static_cast<int>(components_.size()));
  if (mesh.name.empty()) mesh.name = name;
  components_.push_back({id, ComponentKind::kBody, std::move(name), StructuredGrid{}, std::move(mesh)});
  return id;
}

int Configuration::lifting_surface_count() const {
  int n = 0;
  for (const Component& c : components_) n += c.kind == ComponentKind::kLiftingSurface ? 1 : 0;
  return n;
}

bool Configuration::contains(ComponentId id) const {
  return id.valid() && id.value() < static_cast<int>(components_.size());
}

const Component& Configuration::component(ComponentId id) const {
  Validator v;
  v.require(contains(id), "aero.component id = " + std::to_string(id.value()) +
                              ", violated constraint: 0 <= id < component count " +
                              std::to_string(components_.size()));
  v.throw_if_any();
  return components_[static_cast<size_t>(id.value())];
}

void Configuration::set_grid(ComponentId id, StructuredGrid grid) {
  component(id);  // throws for an unknown id
  components_[static_cast<size_t>(id.value())].grid = std::move(grid);
}

std::string Configuration::field(ComponentId id) const {
  const Component& c = component(id);
  const std::string name = c.name.empty() ? "component" + std::to_string(id.value()) : c.name;
  return "aero.components[" + std::to_string(id.value()) + "] (" + name + ")";
}

}  // namespace telltale::aero
