#include "coverage.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <omp.h>

#include "cell_area.hpp"

namespace porefrac::lbm {
namespace {
constexpr double kHalfDiagonal = 0.86602540378443865;  // sqrt(3)/2, cell centre to corner

// Rotates v by the conjugate of unit quaternion q (world -> body).
void to_body(const double q[4], const double v[3], double out[3]) {
  const double w = q[0], x = -q[1], y = -q[2], z = -q[3];
  // t = 2 (q_vec x v); v' = v + w t + q_vec x t
  const double t[3] = {2 * (y * v[2] - z * v[1]), 2 * (z * v[0] - x * v[2]),
                       2 * (x * v[1] - y * v[0])};
  out[0] = v[0] + w * t[0] + (y * t[2] - z * t[1]);
  out[1] = v[1] + w * t[1] + (z * t[0] - x * t[2]);
  out[2] = v[2] + w * t[2] + (x * t[1] - y * t[0]);
}

template <class Emit>
void scan_box(const int lo[3], const int hi[3], const SignedDistance& d, int depth, Emit emit) {
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const double c[3] = {i + 0.5, j + 0.5, k + 0.5};
        const double gamma = cell_fraction(d, c, depth);
        if (gamma > 0.0) emit(i, j, k, gamma);
      }
}

}  // namespace

double cell_fraction(const SignedDistance& d, const double c[3], int depth) {
  const double centre = d(c);
  if (centre <= -kHalfDiagonal) return 1.0;
  if (centre >= kHalfDiagonal) return 0.0;
  const int m = 1 << depth;
  const double h = 1.0 / m;
  int inside = 0;
  for (int a = 0; a < m; ++a)
    for (int b = 0; b < m; ++b)
      for (int e = 0; e < m; ++e) {
        const double p[3] = {c[0] - 0.5 + (a + 0.5) * h, c[1] - 0.5 + (b + 0.5) * h,
                             c[2] - 0.5 + (e + 0.5) * h};
        inside += d(p) <= 0.0;
      }
  return static_cast<double>(inside) / (m * m * m);
}

double particle_distance(const ParticleMotion& m, const double p[3]) {
  const double r[3] = {p[0] - m.x[0], p[1] - m.x[1], p[2] - m.x[2]};
  if (!m.core) return std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]) - m.radius;
  double b[3];
  to_body(m.q, r, b);
  return m.core->signed_distance({b[0], b[1], b[2]}) - m.radius;
}

template <class T>
void add_static_solid(const Grid<T>& g, const SignedDistance& d, double value, int depth,
                      std::vector<Link>& out) {
  const int lo[3] = {0, 0, 0}, hi[3] = {g.nx - 1, g.ny - 1, g.nz - 1};
  scan_box(lo, hi, d, depth, [&](int i, int j, int k, double gamma) {
    out.push_back({g.index(i, j, k), -1, gamma * value});
  });
}

namespace {

// Rotates v by unit quaternion q (body -> world).
void to_world(const double q[4], const double v[3], double out[3]) {
  const double conj[4] = {q[0], -q[1], -q[2], -q[3]};
  to_body(conj, v, out);
}

// The cells that meet the particle's world bounding box (its dilation included): no other
// cell can hold any of it.
void particle_cells(const ParticleMotion& m, const int n[3], int lo[3], int hi[3]) {
  double blo[3], bhi[3];
  for (int a = 0; a < 3; ++a) blo[a] = bhi[a] = m.x[a];
  if (m.core)
    for (const Point& v : m.core->vertices()) {
      double w[3];
      to_world(m.q, v.data(), w);
      for (int a = 0; a < 3; ++a) {
        blo[a] = std::min(blo[a], m.x[a] + w[a]);
        bhi[a] = std::max(bhi[a], m.x[a] + w[a]);
      }
    }
  for (int a = 0; a < 3; ++a) {
    lo[a] = std::max(0, static_cast<int>(std::floor(blo[a] - m.radius)));
    hi[a] = std::min(n[a] - 1, static_cast<int>(std::floor(bhi[a] + m.radius)));
  }
}

// A bare prism (no dilation) standing along z, in world lattice coordinates: its base polygon
// (n corners) and its extent in z.
struct UprightPrism {
  double xy[16];
  int n;
  double z0, z1;
};

// False when the particle is not such a prism (then it is sampled).
bool upright_prism(const ParticleMotion& m, UprightPrism& out) {
  constexpr double kUpright = 1e-9;
  if (!m.core || m.radius != 0.0 || m.core->prism_base() < 0) return false;
  double axis[3];
  const Point a = m.core->prism_axis();
  to_world(m.q, a.data(), axis);
  if (std::abs(axis[0]) > kUpright || std::abs(axis[1]) > kUpright) return false;
  const auto& loop = m.core->face(m.core->prism_base());
  if (loop.size() > 8) return false;
  double zb = 0.0;
  for (std::size_t c = 0; c < loop.size(); ++c) {
    double w[3];
    to_world(m.q, m.core->vertices()[loop[c]].data(), w);
    out.xy[2 * c] = m.x[0] + w[0];
    out.xy[2 * c + 1] = m.x[1] + w[1];
    zb += (m.x[2] + w[2]) / static_cast<double>(loop.size());
  }
  out.n = static_cast<int>(loop.size());
  const double zt = zb + (axis[2] > 0.0 ? 1.0 : -1.0) * m.core->prism_height();
  out.z0 = std::min(zb, zt);
  out.z1 = std::max(zb, zt);
  return true;
}

// The prism's cells, with fractions exact: the base polygon's area in each cell's square times
// the overlap in z.
template <class T>
void upright_prism_links(const Grid<T>& g, const UprightPrism& u, std::int32_t index,
                         std::vector<Link>& out) {
  const int cells[3] = {g.nx, g.ny, g.nz};
  out.clear();
  for_each_prism_cell(u.xy, u.n, u.z0, u.z1, cells, [&](int i, int j, int k, double f) {
    out.push_back({g.index(i, j, k), index, f});
  });
}

// The convex polygon xy (n corners, either orientation) with every edge moved out by d (its
// corners mitred: it contains every point within d of the polygon).
void offset_polygon(const double* xy, int n, double d, double* out) {
  double area2 = 0.0;
  for (int c = 0; c < n; ++c) {
    const int e = (c + 1) % n;
    area2 += xy[2 * c] * xy[2 * e + 1] - xy[2 * e] * xy[2 * c + 1];
  }
  const double side = area2 > 0.0 ? 1.0 : -1.0;  // outward normal of edge (dx, dy): (dy, -dx)
  auto normal = [&](int c, double nv[2]) {
    const int e = (c + 1) % n;
    const double dx = xy[2 * e] - xy[2 * c], dy = xy[2 * e + 1] - xy[2 * c + 1];
    const double len = std::hypot(dx, dy);
    nv[0] = len > 0.0 ? side * dy / len : 0.0;
    nv[1] = len > 0.0 ? -side * dx / len : 0.0;
  };
  for (int c = 0; c < n; ++c) {
    double a[2], b[2];
    normal((c + n - 1) % n, a);
    normal(c, b);
    const double s = d / std::max(1.0 + a[0] * b[0] + a[1] * b[1], 1e-3);
    out[2 * c] = xy[2 * c] + s * (a[0] + b[0]);
    out[2 * c + 1] = xy[2 * c + 1] + s * (a[1] + b[1]);
  }
}

// base's areas on the squares (both row by row), 0 where base has none; false if base covers a
// square that is not one of them.
bool areas_on(const std::vector<PrismColumn>& squares, const std::vector<PrismColumn>& base,
              std::vector<double>& area) {
  area.assign(squares.size(), 0.0);
  std::size_t c = 0;
  for (const PrismColumn& e : base) {
    while (c < squares.size() &&
           (squares[c].j < e.j || (squares[c].j == e.j && squares[c].i < e.i)))
      ++c;
    if (c == squares.size() || squares[c].j != e.j || squares[c].i != e.i) return false;
    area[c++] = e.area;
  }
  return true;
}

// The layers of the grid that prism u covers (a positive overlap), ascending.
void prism_layer_list(const UprightPrism& u, int nz, std::vector<int>& out) {
  int k0, k1;
  prism_layers(u.z0, u.z1, nz, k0, k1);
  out.clear();
  for (int k = k0; k <= k1; ++k)
    if (layer_overlap(u.z0, u.z1, k) > 0.0) out.push_back(k);
}

// exact's links (in cell order) on the cells they have and, for an upright prism, on every
// cell within kCoverMargin of its base, with gamma 0 where exact has none; layout gets the
// columns and layers of those cells (empty if they are not layers of the same columns).
template <class T>
void with_margin(const Grid<T>& g, const ParticleMotion& m, std::int32_t index,
                 const std::vector<Link>& exact, std::vector<Link>& out, PrismLayout& layout) {
  layout.columns.clear();
  layout.layers.clear();
  UprightPrism u;
  if (!upright_prism(m, u)) {
    out = exact;
    return;
  }
  UprightPrism wide = u;
  offset_polygon(u.xy, u.n, kCoverMargin, wide.xy);
  thread_local std::vector<Link> reach;
  upright_prism_links(g, wide, index, reach);
  out.clear();
  std::size_t a = 0;
  for (const Link& r : reach) {
    for (; a < exact.size() && exact[a].cell < r.cell; ++a) out.push_back(exact[a]);
    if (a < exact.size() && exact[a].cell == r.cell)
      out.push_back(exact[a++]);
    else
      out.push_back({r.cell, index, 0.0});
  }
  out.insert(out.end(), exact.begin() + static_cast<std::ptrdiff_t>(a), exact.end());
  if (out.size() != reach.size()) return;  // exact reached past the margin: no layout
  const int cells[3] = {g.nx, g.ny, g.nz};
  prism_columns(wide.xy, wide.n, cells, layout.columns);
  prism_layer_list(wide, g.nz, layout.layers);
  // What the gammas of out hold: u's areas on the layout's squares, and u's heights.
  thread_local std::vector<PrismColumn> base;
  thread_local std::vector<double> area;
  prism_columns(u.xy, u.n, cells, base);
  if (layout.columns.size() * layout.layers.size() != out.size() ||
      !areas_on(layout.columns, base, area)) {
    layout.layers.clear();
    return;
  }
  for (std::size_t c = 0; c < area.size(); ++c) layout.columns[c].area = area[c];
  layout.height.clear();
  for (int k : layout.layers) layout.height.push_back(layer_overlap(u.z0, u.z1, k));
}

// Column c's new area in each layer n of links (overlap height[n]), written where the gamma
// changes, into the merged links too; changes (if any) gets the cells whose gamma changed class.
void set_column(std::size_t c, double area, const std::vector<double>& height, std::size_t nc,
                std::vector<Link>& links, const std::vector<std::uint32_t>& position,
                std::vector<Link>& merged, std::vector<std::size_t>* changes) {
  for (std::size_t n = 0; n < height.size(); ++n) {
    const double gamma = area > 0.0 ? std::min(1.0, area * height[n]) : 0.0;
    Link& l = links[n * nc + c];
    if (gamma == l.gamma) continue;
    if (changes && gamma_class(gamma) != gamma_class(l.gamma)) changes->push_back(l.cell);
    l.gamma = gamma;
    merged[position[n * nc + c]].gamma = gamma;
  }
}

// The kept cells of an upright prism updated in place with the exact gammas of u (what
// keep_cells gives from its exact links), the changed ones written into the merged links too;
// only the squares whose area changed are visited, unless the layers' heights did. False
// (nothing changed) if u covers a square or layer outside the layout.
template <class T>
bool keep_columns(const Grid<T>& g, const UprightPrism& u, PrismLayout& layout,
                  std::vector<Link>& links, const std::vector<std::uint32_t>& position,
                  std::vector<Link>& merged, std::vector<std::size_t>* changes) {
  thread_local std::vector<PrismColumn> exact;
  thread_local std::vector<int> layers;
  thread_local std::vector<double> area, height;
  const int cells[3] = {g.nx, g.ny, g.nz};
  prism_layer_list(u, g.nz, layers);
  if (layers != layout.layers) return false;
  prism_columns(u.xy, u.n, cells, exact);
  if (!areas_on(layout.columns, exact, area)) return false;
  const std::size_t nc = layout.columns.size();
  height.resize(layers.size());
  for (std::size_t n = 0; n < layers.size(); ++n) height[n] = layer_overlap(u.z0, u.z1, layers[n]);
  const bool same_heights = height == layout.height;
  for (std::size_t col = 0; col < nc; ++col) {
    if (same_heights && area[col] == layout.columns[col].area) continue;
    set_column(col, area[col], height, nc, links, position, merged, changes);
    layout.columns[col].area = area[col];
  }
  layout.height.swap(height);
  return true;
}

// before's cells with exact's gammas (0 where exact has none), if exact has no other cells.
bool keep_cells(const std::vector<Link>& exact, const std::vector<Link>& before,
                std::vector<Link>& out) {
  if (exact.size() > before.size()) return false;
  out.resize(before.size());
  std::size_t a = 0;
  for (std::size_t b = 0; b < before.size(); ++b) {
    out[b] = before[b];
    if (a < exact.size() && exact[a].cell == before[b].cell)
      out[b].gamma = exact[a++].gamma;
    else if (a < exact.size() && exact[a].cell < before[b].cell)
      return false;
    else
      out[b].gamma = 0.0;
  }
  return a == exact.size();
}

// The links of one particle, in cell order. A cell whose centre is more than half a diagonal
// outside one of the core's face planes (a lower bound of its distance) holds none of it.
template <class T>
void particle_links(const Grid<T>& g, const ParticleMotion& m, std::int32_t index, int depth,
                    std::vector<Link>& out) {
  if (UprightPrism u; upright_prism(m, u)) {
    upright_prism_links(g, u, index, out);
    return;
  }
  out.clear();
  const int n[3] = {g.nx, g.ny, g.nz};
  int lo[3], hi[3];
  particle_cells(m, n, lo, hi);
  const SignedDistance d = [&m](const double q[3]) { return particle_distance(m, q); };
  for (int k = lo[2]; k <= hi[2]; ++k)
    for (int j = lo[1]; j <= hi[1]; ++j)
      for (int i = lo[0]; i <= hi[0]; ++i) {
        const double c[3] = {i + 0.5, j + 0.5, k + 0.5};
        if (m.core) {
          const double r[3] = {c[0] - m.x[0], c[1] - m.x[1], c[2] - m.x[2]};
          double b[3];
          to_body(m.q, r, b);
          if (m.core->plane_distance({b[0], b[1], b[2]}) - m.radius >= kHalfDiagonal) continue;
        }
        const double gamma = cell_fraction(d, c, depth);
        if (gamma > 0.0) out.push_back({g.index(i, j, k), index, gamma});
      }
}

}  // namespace

template <class T>
void cover(const Grid<T>& g, const std::vector<Link>& static_links,
           const std::vector<ParticleMotion>& p, int depth, Coverage& cov) {
  const long np = static_cast<long>(p.size());
  const bool same_sources = !cov.statics_changed && cov.scratch.size() == p.size() &&
                            cov.static_count == static_links.size();
  cov.scratch.resize(p.size());
  cov.fresh.resize(p.size());
  cov.position.resize(p.size());
  cov.kept_cells.assign(p.size(), 0);
  cov.by_columns.assign(p.size(), 0);
  cov.layout.resize(p.size());
  cov.gamma_class_changes.resize(p.size());
  // Only cells inside static solids can sleep (dormant.hpp): without any, nothing is listed.
  const bool list_changes = cov.static_cores;
#pragma omp parallel for schedule(dynamic, 4) if (np > 8)
  for (long pi = 0; pi < np; ++pi) {
    cov.gamma_class_changes[pi].clear();
    std::vector<std::size_t>* changes = list_changes ? &cov.gamma_class_changes[pi] : nullptr;
    // An upright prism whose base stays within its kept squares: only the squares' areas, once
    // for all layers (the grains of a pseudo-2D slab span all of them).
    if (UprightPrism u;
        same_sources && !cov.layout[pi].layers.empty() && upright_prism(p[pi], u) &&
        keep_columns(g, u, cov.layout[pi], cov.scratch[pi], cov.position[pi], cov.links, changes)) {
      cov.kept_cells[pi] = cov.by_columns[pi] = 1;
      continue;
    }
    thread_local std::vector<Link> exact;
    const auto index = static_cast<std::int32_t>(pi);
    particle_links(g, p[pi], index, depth, exact);
    std::vector<Link>& now = cov.fresh[pi];
    cov.kept_cells[pi] = same_sources && keep_cells(exact, cov.scratch[pi], now);
    if (!cov.kept_cells[pi])
      with_margin(g, p[pi], index, exact, now, cov.layout[pi]);
    else
      cov.layout[pi].layers.clear();  // its areas and heights no longer those of the gammas
  }
  const bool in_place = same_sources && std::all_of(cov.kept_cells.begin(), cov.kept_cells.end(),
                                                    [](std::uint8_t kept) { return kept != 0; });
#pragma omp parallel for schedule(dynamic, 4) if (np > 8)
  for (long pi = 0; pi < np; ++pi) {
    if (cov.by_columns[pi]) continue;  // scratch and links are up to date
    cov.scratch[pi].swap(cov.fresh[pi]);
    if (!in_place) {
      cov.position[pi].resize(cov.scratch[pi].size());
      continue;
    }
    const std::vector<Link>& now = cov.scratch[pi];
    const std::vector<Link>& before = cov.fresh[pi];  // the same cells (kept)
    const std::uint32_t* at = cov.position[pi].data();
    for (std::size_t n = 0; n < now.size(); ++n) {  // a grain's inner cells stay at 1
      if (now[n].gamma == before[n].gamma) continue;
      cov.links[at[n]].gamma = now[n].gamma;
      if (list_changes && gamma_class(now[n].gamma) != gamma_class(before[n].gamma))
        cov.gamma_class_changes[pi].push_back(now[n].cell);
    }
  }
  cov.merged = !in_place;
  if (in_place) return;
  if (cov.statics_changed)
    cov.static_cores = std::any_of(static_links.begin(), static_links.end(),
                                   [](const Link& l) { return l.gamma == 1.0; });
  cov.statics_changed = false;
  cov.static_count = static_links.size();
  // Every source (the static links, then each particle's) is in cell order; the merge puts
  // the links in (cell, source) order, which is the (cell, particle) order a sort would give.
  // Each thread merges the cells of one block of whole rows: counts, prefix sums and slots
  // within its block, offsets from the blocks before it. The result is the same for any
  // number of threads.
  const std::size_t sources = p.size() + 1, rows = static_cast<std::size_t>(g.sy) * g.sz;
  auto source = [&](std::size_t s) -> const std::vector<Link>& {
    return s == 0 ? static_links : cov.scratch[s - 1];
  };
  cov.load_begin.assign(p.size() + 1, 0);
  for (std::size_t pi = 0; pi < p.size(); ++pi)
    cov.load_begin[pi + 1] =
        cov.load_begin[pi] + static_cast<std::uint32_t>(cov.scratch[pi].size());
  cov.count.resize(g.cells);
  cov.slot.resize(g.cells);
  cov.row_has_solid.assign(static_cast<std::size_t>(g.ny) * g.nz, 0);
  std::vector<std::size_t> block_links, block_slots;
#pragma omp parallel
  {
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
#pragma omp single
    {
      block_links.assign(nt + 1, 0);
      block_slots.assign(nt + 1, 0);
    }
    const std::size_t c0 = rows * t / nt * g.sx, c1 = rows * (t + 1) / nt * g.sx;
    std::vector<std::pair<std::size_t, std::size_t>> range(sources);  // links in [c0, c1)
    auto cell_below = [](const Link& l, std::size_t c) { return l.cell < c; };
    for (std::size_t s = 0; s < sources; ++s) {
      const std::vector<Link>& v = source(s);
      const auto lo = std::lower_bound(v.begin(), v.end(), c0, cell_below);
      const auto hi = std::lower_bound(lo, v.end(), c1, cell_below);
      range[s] = {static_cast<std::size_t>(lo - v.begin()),
                  static_cast<std::size_t>(hi - v.begin())};
    }
    std::uint32_t* count = cov.count.data();  // (pointers, so that stores need no reloads)
    std::fill(count + c0, count + c1, 0u);
    for (std::size_t s = 0; s < sources; ++s) {
      const Link* v = source(s).data();
      for (std::size_t n = range[s].first; n < range[s].second; ++n) ++count[v[n].cell];
    }
    std::size_t links = 0, slots = 0;
    for (std::size_t c = c0; c < c1; ++c) {  // count -> first link of the cell, in the block
      const std::uint32_t n = count[c];
      count[c] = static_cast<std::uint32_t>(links);
      links += n;
      slots += n > 0;
    }
    block_links[t + 1] = links;
    block_slots[t + 1] = slots;
#pragma omp barrier
#pragma omp single
    {
      for (int b = 0; b < nt; ++b) {
        block_links[b + 1] += block_links[b];
        block_slots[b + 1] += block_slots[b];
      }
      cov.links.resize(block_links[nt]);
      cov.load_of.resize(block_links[nt]);
      cov.begin.resize(block_slots[nt] + 1);
      cov.slot_cells.resize(block_slots[nt]);
      cov.begin[block_slots[nt]] = static_cast<std::uint32_t>(block_links[nt]);
    }
    const std::size_t link0 = block_links[t];
    Link* out = cov.links.data() + link0;
    for (std::size_t s = 0; s < sources; ++s) {
      const Link* v = source(s).data();
      std::uint32_t* position = s > 0 ? cov.position[s - 1].data() : nullptr;
      const std::uint32_t load0 = s > 0 ? cov.load_begin[s - 1] : 0;
      std::uint32_t* load_of = cov.load_of.data() + link0;
      for (std::size_t n = range[s].first; n < range[s].second; ++n) {
        const std::uint32_t at = count[v[n].cell]++;
        out[at] = v[n];
        load_of[at] = position ? load0 + static_cast<std::uint32_t>(n) : kNoLoad;
        if (position) position[n] = static_cast<std::uint32_t>(link0 + at);
      }
    }
    std::size_t slot = block_slots[t], end = 0;  // count[c] is now the end of cell c's links
    for (std::size_t c = c0; c < c1; ++c) {
      if (count[c] == end) {
        cov.slot[c] = -1;
        continue;
      }
      cov.slot[c] = static_cast<std::int32_t>(slot);
      cov.begin[slot] = static_cast<std::uint32_t>(link0 + end);
      cov.slot_cells[slot++] = c;
      end = count[c];
      const std::size_t row = c / g.sx;  // (j + 1) + sy (k + 1): rows of its own block
      const std::size_t j = row % g.sy - 1, k = row / g.sy - 1;
      cov.row_has_solid[j + static_cast<std::size_t>(g.ny) * k] = 1;
    }
  }
}

void sort_static_links(std::vector<Link>& links) {
  std::stable_sort(links.begin(), links.end(), [](const Link& a, const Link& b) {
    return a.cell != b.cell ? a.cell < b.cell : a.particle < b.particle;
  });
}

template void add_static_solid(const Grid<float>&, const SignedDistance&, double, int,
                               std::vector<Link>&);
template void add_static_solid(const Grid<double>&, const SignedDistance&, double, int,
                               std::vector<Link>&);
template void cover(const Grid<float>&, const std::vector<Link>&,
                    const std::vector<ParticleMotion>&, int, Coverage&);
template void cover(const Grid<double>&, const std::vector<Link>&,
                    const std::vector<ParticleMotion>&, int, Coverage&);

}  // namespace porefrac::lbm
