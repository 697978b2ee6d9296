#pragma once
// Exact area of a convex polygon inside one lattice cell's square (lattice coordinates), for
// the sub-cell coverage of flow channels and of prisms standing along z.
#include <algorithm>
#include <cmath>
#include <vector>

namespace porefrac::lbm {

// Fraction of the unit square [i, i+1] x [j, j+1] inside the convex polygon of n <= 8 corners
// xy[2k], xy[2k+1] (either orientation; repeated corners allowed).
double square_fraction(const double* xy, int n, int i, int j);

// The squares of row j ([j, j+1] in y) that can hold part of the convex polygon, [first,
// last], and those wholly inside it, [inner_first, inner_last] (empty when inner_first >
// inner_last). A strip's chords bound its squares: the polygon's left edge is convex in y, its
// right edge concave, so over the strip they are innermost at the strip's ends.
struct RowSpan {
  int first, last, inner_first, inner_last;
};
RowSpan row_span(const double* xy, int n, int j);

// The squares (i, j) of an nx x ny grid (cells[0], cells[1]) that the convex polygon xy (n
// corners) covers, with the polygon's area in each, row by row (j, then i, ascending).
struct PrismColumn {
  int i, j;
  double area;
};
inline void prism_columns(const double* xy, int n, const int cells[3],
                          std::vector<PrismColumn>& out) {
  double lo[2] = {xy[0], xy[1]}, hi[2] = {xy[0], xy[1]};
  for (int c = 1; c < n; ++c)
    for (int d = 0; d < 2; ++d) {
      lo[d] = std::min(lo[d], xy[2 * c + d]);
      hi[d] = std::max(hi[d], xy[2 * c + d]);
    }
  const int i0 = std::max(0, static_cast<int>(std::floor(lo[0])));
  const int i1 = std::min(cells[0] - 1, static_cast<int>(std::floor(hi[0])));
  const int j0 = std::max(0, static_cast<int>(std::floor(lo[1])));
  const int j1 = std::min(cells[1] - 1, static_cast<int>(std::floor(hi[1])));
  out.clear();
  for (int j = j0; j <= j1; ++j) {
    const RowSpan r = row_span(xy, n, j);
    for (int i = std::max(i0, r.first); i <= std::min(i1, r.last); ++i) {
      const bool inner = i >= r.inner_first && i <= r.inner_last;
      if (const double a = inner ? 1.0 : square_fraction(xy, n, i, j); a > 0.0)
        out.push_back({i, j, a});
    }
  }
}

// The layers [k0, k1] of an nz-cell grid that [z0, z1] can overlap, and the overlap of layer k.
inline void prism_layers(double z0, double z1, int nz, int& k0, int& k1) {
  k0 = std::max(0, static_cast<int>(std::floor(z0)));
  k1 = std::min(nz - 1, static_cast<int>(std::floor(z1)));
}
inline double layer_overlap(double z0, double z1, int k) {
  return std::min<double>(z1, k + 1) - std::max<double>(z0, k);
}

// Calls emit(i, j, k, fraction) for every cell of an nx x ny x nz grid that the convex polygon
// xy (n corners) extruded over [z0, z1] covers, with its exact volume fraction (lattice units):
// each layer's cells are the polygon's columns, in their order.
template <class Emit>
void for_each_prism_cell(const double* xy, int n, double z0, double z1, const int cells[3],
                         Emit emit) {
  thread_local std::vector<PrismColumn> columns;  // the polygon's area in each (i, j) square
  prism_columns(xy, n, cells, columns);
  int k0, k1;
  prism_layers(z0, z1, cells[2], k0, k1);
  for (int k = k0; k <= k1; ++k) {
    const double h = layer_overlap(z0, z1, k);
    if (h <= 0.0) continue;
    for (const PrismColumn& c : columns) emit(c.i, c.j, k, std::min(1.0, c.area * h));
  }
}

}  // namespace porefrac::lbm
