#pragma once
// Fracture-dependent conductivity (seed section 3.1.1): the gap between two bonded grains is a
// flow channel partly filled with virtual solid (solid fraction gamma) while the bond holds,
// and fully open once it breaks. A bond's channel is the union of its pieces (bonds_t: convex
// quads in x-y extruded over a z range, from the solid's true geometry); each cell gets
// gamma times the exact fraction of its volume inside the pieces, so channels narrower than a
// few cells still conduct and pieces that meet at a junction neither overlap nor leave a gap.
#include <cstdint>
#include <vector>

#include "coverage.hpp"
#include "porefrac/bonds_t.hpp"
#include "run/units.hpp"

namespace porefrac::lbm {

struct Channel {
  std::int32_t bond;
  std::vector<Link> links;  // particle -1: static
};

// The channels of the bonds that are intact (bonds never intact get none: they are open).
template <class T>
std::vector<Channel> flow_channels(const Grid<T>& g, const porefrac::bonds_t& bonds,
                                   const scene::LatticeUnits& u, double gamma);

}  // namespace porefrac::lbm
