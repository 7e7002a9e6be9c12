// SPDX-License-Identifier: GPL-3.0-or-later
// What the aero solver sees: a configuration of components, each named by a ComponentId
// (docs/theory.md §1, §3). Today every component is a lifting surface (a sail, a wing
// mast): a vortex-ring lattice whose trailing edge sheds a wake; or a thick body (mast,
// hull: a closed source-doublet panel mesh, internal Dirichlet condition, docs/bodies.md),
// solved in one mixed system with the sails. Bodies shed no wake yet (a transom's wake
// would be a further ShedEdge value).
//
// Usage:
//   aero::Configuration config;
//   const aero::ComponentId main = config.add_lifting_surface("main", grid);
//   ... step_result.surface(main)->loads.lift_N ...
#pragma once
#include <compare>
#include <string>
#include <vector>

#include "bodies/body_mesh.h"
#include "core/types.h"

namespace telltale::aero {

/// Names one component of a Configuration; every result (surface, wake) carries it.
/// Given out by Configuration::add_lifting_surface; default-constructed = no component.
class ComponentId {
 public:
  constexpr ComponentId() = default;
  constexpr explicit ComponentId(int value) : value_(value) {}
  constexpr int value() const { return value_; }
  constexpr bool valid() const { return value_ >= 0; }
  friend constexpr auto operator<=>(const ComponentId&, const ComponentId&) = default;

 private:
  int value_ = -1;
};

enum class ComponentKind {
  kLiftingSurface,  ///< thin vortex-ring lattice on a StructuredGrid (docs/theory.md §3)
  kBody,            ///< closed source-doublet panel mesh (docs/bodies.md)
};

/// The edge a wake is shed from. A lifting surface sheds from its trailing edge, the grid
/// edge i = ni-1 (a sail's leech, a wing mast's trailing edge).
enum class ShedEdge {
  kTrailingEdge,
};

struct Component {
  ComponentId id;
  ComponentKind kind = ComponentKind::kLiftingSurface;
  std::string name;  ///< for messages and labels only: results are matched by id
  /// Lifting surface: i chordwise luff (0) -> leech (ni-1), j foot (0) -> head (nj-1),
  /// (dP/di x dP/dj) pointing to WINDWARD; the edge i = ni-1 sheds the wake.
  StructuredGrid grid;
  /// Body: the panel mesh, outward normals (bodies/body_mesh.h); a mesh open on Z = 0
  /// (mirror_z0) needs the solver's mirror.
  bodies::BodyMesh body;
};

class Configuration {
 public:
  /// Adds a lifting surface and returns its id (the grid is checked by the solver).
  ComponentId add_lifting_surface(std::string name, StructuredGrid grid);
  /// Adds a body and returns its id. Bodies come after every lifting surface (a lifting
  /// surface added after a body throws ValidationError), so that the lifting surfaces'
  /// ids are 0..n-1 as before; the mesh is checked by the solver.
  ComponentId add_body(std::string name, bodies::BodyMesh mesh);
  /// Replaces the grid of lifting surface `id`. Throws ValidationError for an unknown id.
  void set_grid(ComponentId id, StructuredGrid grid);

  const std::vector<Component>& components() const { return components_; }
  /// Throws ValidationError for an unknown id.
  const Component& component(ComponentId id) const;
  bool contains(ComponentId id) const;
  int lifting_surface_count() const;
  int body_count() const { return int(components_.size()) - lifting_surface_count(); }
  /// "components[k] (name)": the field prefix of this component's messages.
  std::string field(ComponentId id) const;

 private:
  std::vector<Component> components_;  // components_[k].id == ComponentId(k)
};

}  // namespace telltale::aero
