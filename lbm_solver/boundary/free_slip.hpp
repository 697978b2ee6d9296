#pragma once
// Free slip: a symmetry plane, by specular reflection of the population that left the first
// layer. Scene name "free_slip"; no keys.
#include <array>

#include "boundary/condition.hpp"
#include "run/units.hpp"

namespace porefrac::lbm {

struct FreeSlip {
  static constexpr const char* kName = "free_slip";
  static constexpr std::array<const char*, 0> kKeys{};
  static constexpr bool kPaired = false;
  static constexpr bool kCopy = true;  // apply copies src to dst: kept as a CopyLink
  static constexpr int kRank = 1;

  template <class Reader>
  static FreeSlip read(const Reader&, const scene::LatticeUnits&) {
    return {};
  }
  static void cross(int axis, LinkGeometry& l) {
    cross_face(axis, l);
    l.src[axis] = l.x[axis];  // the population left the first layer at this height
    l.mirror[axis] = -l.mirror[axis];
  }
  template <class T>
  GhostLink link(const Grid<T>& g, const LinkGeometry& l) const {
    int r = 0;
    while (kE[r][0] != l.mirror[0] || kE[r][1] != l.mirror[1] || kE[r][2] != l.mirror[2]) ++r;
    int src[3] = {l.src[0], l.src[1], l.src[2]};
    for (int a = 0; a < 3; ++a)
      if (src[a] < 0 || src[a] >= l.n[a]) src[a] = l.x[a];  // mixed with periodic: stay
    return {l.dst(g), r * g.cells + g.index(src[0], src[1], src[2]), l.target(g), l.q, 0.0};
  }
  template <class T>
  static void apply(Grid<T>& g, const GhostLink& l) {
    g.f[l.dst] = g.f[l.src];
  }
};

}  // namespace porefrac::lbm
