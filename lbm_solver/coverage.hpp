#pragma once
// Which cells each solid covers, and by what solid fraction gamma (seed eqs. 12-14). A cell
// covered by several solids keeps one link per solid, so each particle's force comes from its
// own share; links are sorted by (cell, particle), which fixes the order of every sum. Static
// solids (walls, porous regions) have particle index -1 and are at rest.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "cell_area.hpp"
#include "grid.hpp"
#include "polyhedron.hpp"

namespace porefrac::lbm {

struct ParticleMotion {  // lattice units
  double x[3], v[3], w[3];
  double radius;                       // sphere radius, or dilation radius of a spheropolyhedron
  double q[4] = {1.0, 0.0, 0.0, 0.0};  // orientation w, x, y, z (body to world)
  const ConvexPolyhedron* core = nullptr;  // null: a sphere
  double reach() const { return radius + (core ? core->bounding_radius() : 0.0); }
};

struct Link {
  std::size_t cell;
  std::int32_t particle;  // -1: static solid
  double gamma;
};

// An upright prism's kept cells as layers of the same squares: layer n's link of column c is
// the particle's link n * columns.size() + c (in cell order). Empty: not known for this set.
struct PrismLayout {
  std::vector<PrismColumn> columns;  // row by row, each with the base's area its gammas hold
  std::vector<int> layers;           // k, ascending
  std::vector<double> height;        // per layer, the prism's overlap its gammas hold
};

struct Coverage {
  std::vector<Link> links;           // sorted by cell, then particle
  std::vector<std::uint32_t> begin;  // links of slot s: [begin[s], begin[s+1])
  std::vector<std::int32_t> slot;    // per grid cell: -1 or its slot
  std::vector<std::size_t> slot_cells;
  std::vector<std::uint8_t> row_has_solid;           // per (j, k) row: any slot in it
  std::vector<std::vector<Link>> scratch;            // per particle, its links in cell order
  std::vector<std::vector<std::uint32_t>> position;  // per particle, where they are in links
  // Moving links' loads are kept particle by particle, each particle's in cell order: link l's
  // at load_of[l] (kNoLoad for a static link), particle i's in [load_begin[i], load_begin[i+1]).
  std::vector<std::uint32_t> load_of;
  std::vector<std::uint32_t> load_begin;
  std::vector<std::uint32_t> count;      // per cell, for the merge
  std::vector<std::vector<Link>> fresh;  // per particle, this imprint's links
  std::vector<std::uint8_t> kept_cells;  // per particle: it keeps scratch's cells (fresh holds
                                         // their new gammas, unless by_columns)
  std::vector<PrismLayout> layout;       // per particle, of scratch's cells
  std::vector<std::uint8_t> by_columns;  // per particle: scratch updated in place, column-wise
  // Set by whoever changes the static links that cover() gets; cover() then merges anew.
  bool statics_changed = true;
  std::size_t static_count = 0;  // static links of the last merge
  // What the cells left out of the update (dormant.hpp) need: whether the last cover() merged,
  // and else, per particle, the cells where one of its gammas changed between 0, 1 and neither
  // (listed only while some static link has gamma 1: without one nothing sleeps).
  bool merged = true;
  bool static_cores = false;  // some static link has gamma 1 (of the last merge)
  std::vector<std::vector<std::size_t>> gamma_class_changes;
  std::vector<std::uint8_t> solid_core;  // per grid cell: one link of gamma > 0, of gamma 1
  std::vector<std::uint8_t> asleep;      // per grid cell: not updated (empty: none)
  std::size_t asleep_count = 0;
};

// 0, 1, or 2 for neither: a cell's links of these classes decide whether it may sleep.
inline int gamma_class(double gamma) {
  return gamma == 0.0 ? 0 : gamma == 1.0 ? 1 : 2;
}

inline constexpr std::uint32_t kNoLoad = 0xffffffffu;  // Coverage::load_of of a static link

// How far (lattice units) an upright prism's cells reach beyond its base (see cover()).
inline constexpr double kCoverMargin = 0.25;

// Signed distance (lattice units, negative inside) to a solid's surface.
using SignedDistance = std::function<double(const double p[3])>;

// Solid fraction of the unit cell centred at c: cells whose centre is more than half a
// diagonal inside or outside are decided at once; the rest are sampled on a (2^depth)^3 grid.
double cell_fraction(const SignedDistance& d, const double c[3], int depth);

// The signed distance of a particle in world (lattice) coordinates.
double particle_distance(const ParticleMotion& m, const double p[3]);

// Links of static solids, computed once: gamma = fraction * value inside the region.
template <class T>
void add_static_solid(const Grid<T>& g, const SignedDistance& d, double value, int depth,
                      std::vector<Link>& out);

// Sorts static links by (cell, particle), keeping the given order among equal keys.
void sort_static_links(std::vector<Link>& links);

// Rebuilds cov from the static links (sorted by sort_static_links) plus the particles (keeps
// storage between steps). A particle keeps the cells of its last links while it covers no
// others, those it left with gamma 0 (links of gamma 0 hold nothing: the collisions skip
// them); when it needs a new set, an upright prism takes the cells within kCoverMargin of its
// base, so that small motions keep it. When the static links are those of the last call
// (statics_changed false) and every particle keeps its cells, only the particles' gammas are
// rewritten in place: the merge would put every link where it already is.
template <class T>
void cover(const Grid<T>& g, const std::vector<Link>& static_links,
           const std::vector<ParticleMotion>& p, int depth, Coverage& cov);

// Kept for tests and callers without static solids.
template <class T>
void cover_spheres(const Grid<T>& g, const std::vector<ParticleMotion>& p, int depth,
                   Coverage& cov) {
  cover(g, {}, p, depth, cov);
}

}  // namespace porefrac::lbm
