#pragma once
// Cells left out of the update (fluid.lattice.solid_interiors). A cell wholly inside one static
// solid (its only link of gamma > 0 is a static one of gamma 1, so B = 1) sends each population
// back the way it came. If its 14 neighbours are such cells too, what it holds only ever goes to
// fully solid cells at rest, which send it back: nothing it holds reaches a cell with fluid, and
// it is not updated at all ("asleep"). Its populations are made symmetric when it falls asleep
// (f_q = f_-q: its density kept, the momentum that bounces to and fro dropped), in both copies
// of the grid, so that its neighbours pull the same values on either step: for a fluid that
// starts at rest that is what the update would keep there, and the cells with fluid get the
// same bits either way. A particle inside a static solid's interior wakes the cells it covers
// and their neighbours. (The interiors of particles are always updated: a moving particle's
// spins up the fluid inside it, whose inertia its load carries.)
#include <cstddef>
#include <cstdint>
#include <vector>

#include "collide_stream.hpp"
#include "coverage.hpp"
#include "grid.hpp"

namespace porefrac::lbm {

// Whether static solids' interiors sleep (default) or every cell is updated.
enum class SolidInteriors { kSkipStatic, kUpdate };
inline constexpr const char* kSolidInteriorsNames[] = {"skip_static", "update"};

struct Dormancy {
  SolidInteriors which = SolidInteriors::kSkipStatic;
  bool wrap[3] = {false, false, false};  // periodic axes: neighbours across them are real cells
};

// Brings cov.asleep (per grid cell, 1: not updated) up to date with the coverage that cover()
// left: anew after a merge or when `anew`, else around the cells cover() listed as changed.
// Cells that fall asleep get symmetric populations in g.f and g.next and loads 0. Returns how
// many cells sleep.
template <class T>
std::size_t update_asleep(Grid<T>& g, const Dormancy& d, Coverage& cov,
                          std::vector<LinkLoad>& loads, bool anew);

}  // namespace porefrac::lbm
