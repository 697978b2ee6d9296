#pragma once
// The box-face conditions a scene can name in [fluid.boundaries] and [[fluid.inlets]].
// Adding one is one new header (what it provides: boundary/condition.hpp) plus one row here
// (its #include and its name in Conditions). The shared ghost-cell loops are in boundary.cpp.
#include <tuple>
#include <variant>

#include "registry_helpers.hpp"

#include "boundary/free_slip.hpp"
#include "boundary/periodic.hpp"
#include "boundary/pressure.hpp"
#include "boundary/velocity.hpp"
#include "boundary/wall.hpp"

namespace porefrac::lbm {

using Conditions = std::tuple<Wall, FreeSlip, Periodic, Velocity, Pressure>;  // first: default

// The condition of a face (or part of one) with its parameters, lattice units.
using FaceCondition = registry::variant_of<Conditions>;

inline int rank(const FaceCondition& c) {
  return std::visit([](const auto& u) { return std::decay_t<decltype(u)>::kRank; }, c);
}
inline bool paired(const FaceCondition& c) {
  return std::visit([](const auto& u) { return std::decay_t<decltype(u)>::kPaired; }, c);
}

}  // namespace porefrac::lbm
