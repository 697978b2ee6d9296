#pragma once
// The scene keys a contact law reads: particle contacts and walls name the same parameters
// differently ([solid.contact] normal_stiffness, [solid] wall_stiffness).
#include <string>

#include "run/toml_reader.hpp"

namespace porefrac::dem {

struct LawKeys {
  std::string law;  // key naming the law (default: linear_spring)
  std::string normal_stiffness, tangential_stiffness, friction, restitution;
};

inline const LawKeys kParticleLawKeys{"law", "normal_stiffness", "tangential_stiffness", "friction",
                                      "restitution"};
inline const LawKeys kWallLawKeys{"wall_law", "wall_stiffness", "wall_tangential_stiffness",
                                  "wall_friction", "restitution"};

}  // namespace porefrac::dem
