#pragma once
// Distribution functions on a box of nx*ny*nz fluid cells surrounded by one layer of ghost
// cells. Structure of arrays, two copies: the kernel pulls from f and writes next. Ghost cells
// are never collided; boundary conditions fill the populations they send into the box.
// Lattice coordinates: interior cell (i, j, k), 0-based, has its centre at (i+.5, j+.5, k+.5);
// the box faces lie at 0 and n along each axis.
// Each direction's plane starts on a 64-byte boundary and so does every row's first interior
// cell: kLead - 1 unused values precede the low ghost cell, and sx (hence cells) is a multiple
// of kLead. The kernel stores whole aligned vectors non-temporally, and no cache line holds
// cells of two rows.
#include <array>
#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

#include "lattice.hpp"

namespace porefrac::lbm {

// Allocates on 64-byte boundaries (one cache line, one AVX-512 vector).
template <class T>
struct CacheAligned {
  using value_type = T;
  static constexpr std::align_val_t kAlign{64};
  CacheAligned() = default;
  template <class U>
  CacheAligned(const CacheAligned<U>&) {}
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(n * sizeof(T), kAlign)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlign); }
  template <class U>
  bool operator==(const CacheAligned<U>&) const {
    return true;
  }
};

template <class T>
class Grid {
 public:
  Grid(int nx, int ny, int nz);

  static constexpr int kLead = 64 / sizeof(T);  // values per cache line

  int nx, ny, nz;     // interior cells
  int sx, sy, sz;     // padded extents (sx >= kLead + nx + 1)
  std::size_t cells;  // values per direction plane: sx * sy * sz
  using Storage = std::vector<T, CacheAligned<T>>;
  Storage f, next;                          // f[q * cells + cell]: post-collision populations
  std::array<std::ptrdiff_t, kQ> offset{};  // index shift of e_q

  std::size_t index(int i, int j, int k) const {  // interior 0-based coordinates, -1..n allowed
    return static_cast<std::size_t>(i + kLead) +
           static_cast<std::size_t>(sx) *
               (static_cast<std::size_t>(j + 1) + static_cast<std::size_t>(sy) * (k + 1));
  }
  std::array<int, 3> coords(std::size_t cell) const {  // index() inverted
    const std::size_t row = cell / static_cast<std::size_t>(sx);
    return {static_cast<int>(cell % static_cast<std::size_t>(sx)) - kLead,
            static_cast<int>(row % static_cast<std::size_t>(sy)) - 1,
            static_cast<int>(row / static_cast<std::size_t>(sy)) - 1};
  }
  bool interior(int i, int j, int k) const {
    return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz;
  }
  T& at(int q, std::size_t cell) { return f[q * cells + cell]; }
  T at(int q, std::size_t cell) const { return f[q * cells + cell]; }
  // Sets every cell to equilibrium with density rho and velocity u.
  void fill_equilibrium(double rho, const double u[3]);
  // Pre-collision populations of an interior cell (valid once boundaries are applied).
  void gather(std::size_t cell, double* fi) const {
    for (int q = 0; q < kQ; ++q) fi[q] = f[q * cells + cell - offset[q]];
  }
  void swap() { f.swap(next); }
  // Total mass of the interior cells (post-collision populations), lattice units.
  double mass() const {
    double m = 0.0;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i)
          for (int q = 0; q < kQ; ++q) m += at(q, index(i, j, k));
    return m;
  }
};

extern template class Grid<float>;
extern template class Grid<double>;

}  // namespace porefrac::lbm
