#pragma once
// What every box-face condition shares: a ghost link as the shared loop of boundary.cpp builds
// it (LinkGeometry) and the link it becomes (GhostLink); and the interface one condition
// implements (one header per condition, listed in boundary/registry.hpp).
//
// A condition C is a struct holding its parameters in lattice units, with
//   static constexpr const char* kName;       its name in [fluid.boundaries] and fluid.inlets
//   static constexpr std::array<const char*, N> kKeys;  the keys it reads: with none it is
//                                             named by a string ("wall"); with some, by a table
//                                             {type = kName, keys...} or an [[fluid.inlets]]
//                                             element on part of a face
//   static constexpr int kRank;               where a diagonal link crosses several faces
//                                             (edges, corners) the highest rank decides
//   static constexpr bool kPaired;            holds on both faces of an axis or neither, and
//                                             not on part of a face
//   template <class Reader> static C read(const Reader& t, const scene::LatticeUnits& u);
//                                             reads its keys (SI) into lattice units
//   static void cross(int axis, LinkGeometry& l);   what crossing its face does to the link
//                                             (most: cross_face)
//   template <class T> GhostLink link(const Grid<T>& g, const LinkGeometry& l) const;
//                                             the link, once the link's faces are crossed
//   template <class T> static void apply(Grid<T>& g, const GhostLink& l);
//                                             fills the ghost population before each update
// A link reads interior populations only and writes one ghost population, so the order in
// which links are applied does not matter.
#include <cstddef>

#include "grid.hpp"

namespace porefrac::lbm {

struct GhostLink {
  std::size_t dst;   // q * cells + ghost cell: the population the ghost sends into the box
  std::size_t src;   // the population it is built from
  std::size_t cell;  // the interior cell whose moments it reads
  int q;
  double value;  // the condition's constant for this link
};

// A link from ghost cell `ghost` along e_q into the interior cell x = ghost + e_q, while the
// faces it crosses (one, or two or three at edges and corners) are applied in axis order.
struct LinkGeometry {
  int ghost[3], x[3], n[3];  // n: the interior size
  int q;
  int src[3];     // where a copied population comes from; starts at the ghost
  int normal[3];  // the ghost's neighbour across the faces crossed; starts at the ghost
  int mirror[3];  // e_q with the components of specular faces flipped
  template <class T>
  std::size_t dst(const Grid<T>& g) const {
    return q * g.cells + g.index(ghost[0], ghost[1], ghost[2]);
  }
  template <class T>
  std::size_t target(const Grid<T>& g) const {
    return g.index(x[0], x[1], x[2]);
  }
};

// Crossing a face that neither wraps nor mirrors: the ghost's neighbour across it is in the
// link's target layer.
inline void cross_face(int axis, LinkGeometry& l) {
  l.normal[axis] = l.x[axis];
}

}  // namespace porefrac::lbm
