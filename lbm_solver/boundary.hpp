#pragma once
// Box-face boundary conditions as ghost-cell fills: before each update, every population a
// ghost cell sends into the box is set so that the pull kernel sees the wanted condition.
// The conditions are the rows of boundary/registry.hpp; this is the machinery they share:
// links are built once (edges and corners resolve to one condition per link, see build), and
// applied condition by condition.
#include <array>
#include <cstddef>
#include <cstdint>
#include <tuple>
#include <vector>

#include "boundary/registry.hpp"
#include "grid.hpp"

namespace porefrac::lbm {

// A condition on part of a face (an injection hole): tangential cell ranges [lo, hi) along the
// face's two other axes, in increasing axis order.
struct FaceRegion {
  int face;  // 2 * axis + (0 low, 1 high)
  int lo[2], hi[2];
  FaceCondition condition;
};

struct BoundarySetup {
  std::array<FaceCondition, 6> faces;  // x_low, x_high, y_low, y_high, z_low, z_high
  std::vector<FaceRegion> regions;
};

// A link of a copying condition (kCopy) by its two population indices: an eighth of the bytes
// of a GhostLink, which the periodic faces of a thin slab read by the million every step.
struct CopyLink {
  std::uint32_t dst, src;
};

class Boundaries {
 public:
  template <class T>
  Boundaries(const Grid<T>& g, const BoundarySetup& setup);
  // ramp in [0, 1] scales the gauge pressure of the conditions that can ramp (kRamps).
  template <class T>
  void apply(Grid<T>& g, double ramp = 1.0) const;
  std::size_t links() const;
  // The no-slip walls' links (their ghost populations are the cell's own, bounced).
  const std::vector<GhostLink>& wall_links() const { return links_[0]; }

 private:
  // The links of each condition, in registry order; a copying condition's are in copies_ when
  // their indices fit in 32 bits.
  std::array<std::vector<GhostLink>, std::tuple_size_v<Conditions>> links_;
  std::array<std::vector<CopyLink>, std::tuple_size_v<Conditions>> copies_;
};

}  // namespace porefrac::lbm
