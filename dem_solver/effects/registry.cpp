#include "effects/registry.hpp"

#include "effects/body_loads.hpp"
#include "effects/cohesion.hpp"
#include "effects/particle_contact.hpp"
#include "effects/wall_contact.hpp"

namespace porefrac::dem {

const std::vector<EffectRow>& effect_registry() {
  static const std::vector<EffectRow> rows{
      {"gravity", false, &read_gravity},
      {"buoyancy", true, &read_buoyancy},
      {kHydrodynamics, true, &read_hydrodynamics},
      {"global_damping", false, &read_global_damping},
      {"wall_contact", false, &read_wall_contact},
      {"particle_contact", false, &read_particle_contact},
      {kCohesion, false, &read_cohesion},
  };
  return rows;
}

const EffectRow* find_effect(const std::string& name) {
  for (const auto& row : effect_registry())
    if (name == row.name) return &row;
  return nullptr;
}

std::string effect_names() {
  std::string s;
  for (const auto& row : effect_registry()) s += std::string(s.empty() ? "" : ", ") + row.name;
  return s;
}

}  // namespace porefrac::dem
