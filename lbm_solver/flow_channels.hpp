#pragma once
// Fracture-dependent conductivity (seed section 3.1.1): the gap between two bonded faces is a
// flow channel partly filled with virtual solid (solid fraction gamma) while the bond holds,
// and fully open once it breaks. The channel of a bond is taken as the cells whose centres lie
// within half the gap (at least half a cell) of the bond's mid-plane and within a disc of the
// bond's area around its centre (bonds_t gives centre, normal, area and gap, not the face
// outline).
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

template <class T>
std::vector<Channel> flow_channels(const Grid<T>& g, const porefrac::bonds_t& bonds,
                                   const scene::LatticeUnits& u, double gamma);

}  // namespace porefrac::lbm
