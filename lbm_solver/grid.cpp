#include "grid.hpp"

namespace porefrac::lbm {
template <class T>
Grid<T>::Grid(int nx_, int ny_, int nz_)
    : nx(nx_),
      ny(ny_),
      nz(nz_),
      sx((nx_ + kLead + 1 + kLead - 1) / kLead * kLead),  // nx + kLead + 1, rounded up
      sy(ny_ + 2),
      sz(nz_ + 2),
      cells(static_cast<std::size_t>(sx) * sy * sz),  // a multiple of kLead, as sx is
      f(kQ * cells, T(0)),
      next(kQ * cells, T(0)) {
  for (int q = 0; q < kQ; ++q)
    offset[q] = kE[q][0] + static_cast<std::ptrdiff_t>(sx) * (kE[q][1] + sy * kE[q][2]);
  const double rest[3] = {0.0, 0.0, 0.0};
  fill_equilibrium(1.0, rest);
}

template <class T>
void Grid<T>::fill_equilibrium(double rho, const double u[3]) {
  for (int q = 0; q < kQ; ++q) {
    const T feq = static_cast<T>(equilibrium(q, rho, u[0], u[1], u[2]));
    for (std::size_t c = 0; c < cells; ++c) f[q * cells + c] = feq;
  }
}

template class Grid<float>;
template class Grid<double>;

}  // namespace porefrac::lbm
