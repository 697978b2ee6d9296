#pragma once
// No-slip wall at the face: half-way bounce-back. Scene name "wall" (the default of every
// face); no keys.
#include <array>

#include "boundary/condition.hpp"
#include "run/units.hpp"

namespace porefrac::lbm {

struct Wall {
  static constexpr const char* kName = "wall";
  static constexpr std::array<const char*, 0> kKeys{};
  static constexpr bool kPaired = false;
  static constexpr int kRank = 4;

  template <class Reader>
  static Wall read(const Reader&, const scene::LatticeUnits&) {
    return {};
  }
  static void cross(int axis, LinkGeometry& l) { cross_face(axis, l); }
  template <class T>
  GhostLink link(const Grid<T>& g, const LinkGeometry& l) const {
    const std::size_t cell = l.target(g);
    return {l.dst(g), kOpp[l.q] * g.cells + cell, cell, l.q, 0.0};
  }
  template <class T>
  static void apply(Grid<T>& g, const GhostLink& l) {
    g.f[l.dst] = g.f[l.src];
  }
};

}  // namespace porefrac::lbm
