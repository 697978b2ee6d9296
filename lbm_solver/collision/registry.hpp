#pragma once
// The collision operators a scene can name in fluid.lattice.collision. Adding one is one new
// header (what it provides: collision/operator.hpp) plus one row here (its #include and its
// name in Operators). The kernels are instantiated for every row (collide_stream.cpp).
#include <string>
#include <variant>

#include "registry_helpers.hpp"

#include "collision/bgk.hpp"
#include "collision/trt.hpp"

namespace porefrac::lbm {

using Operators = std::tuple<Bgk, Trt>;  // the first row is the default

// The chosen operator with its parameters.
using Collision = registry::variant_of<Operators>;

inline const char* collision_name(const Collision& c) {
  return registry::name_of(c);
}
inline std::string describe(const Collision& c, double tau) {
  return std::visit([&](const auto& op) { return op.describe(tau); }, c);
}

}  // namespace porefrac::lbm
