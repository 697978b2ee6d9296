#pragma once
// Periodic faces: the ghost copies the population leaving the opposite side of the box. Scene
// name "periodic"; no keys; both faces of an axis must say so.
#include <array>

#include "boundary/condition.hpp"
#include "run/units.hpp"

namespace porefrac::lbm {

struct Periodic {
  static constexpr const char* kName = "periodic";
  static constexpr std::array<const char*, 0> kKeys{};
  static constexpr int kRank = 0;
  static constexpr bool kPaired = true;
  static constexpr bool kCopy = true;  // apply copies src to dst: kept as a CopyLink

  template <class Reader>
  static Periodic read(const Reader&, const scene::LatticeUnits&) {
    return {};
  }
  static void cross(int axis, LinkGeometry& l) {
    l.src[axis] = (l.ghost[axis] + l.n[axis]) % l.n[axis];
    l.normal[axis] = l.src[axis];
  }
  template <class T>
  GhostLink link(const Grid<T>& g, const LinkGeometry& l) const {
    return {l.dst(g), l.q * g.cells + g.index(l.src[0], l.src[1], l.src[2]), l.target(g), l.q, 0.0};
  }
  template <class T>
  static void apply(Grid<T>& g, const GhostLink& l) {
    g.f[l.dst] = g.f[l.src];
  }
};

}  // namespace porefrac::lbm
