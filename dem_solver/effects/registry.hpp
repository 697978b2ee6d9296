#pragma once
// Every effect a scene can name in solid.effects, one row each (LAMMPS's style tables are the
// model). The row order is the order of the force sum, fixed so that sums do not depend on the
// order the scene lists effects in. Adding an effect is one new file plus one row in
// registry.cpp.
#include <string>
#include <vector>

#include "effects/effect.hpp"

namespace porefrac::dem {

// Effect names the solid's own code refers to.
inline constexpr const char* kHydrodynamics = "hydrodynamics";
inline constexpr const char* kCohesion = "cohesion";

struct EffectRow {
  const char* name;
  bool needs_fluid;  // reads the fluid's properties or loads: refused without [fluid]
  EffectReader read;
};

// In force-sum order.
const std::vector<EffectRow>& effect_registry();
const EffectRow* find_effect(const std::string& name);
// "gravity, buoyancy, ..." for messages.
std::string effect_names();

}  // namespace porefrac::dem
