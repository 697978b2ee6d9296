#pragma once
// D3Q15 velocity set in the seed's ordering (eq. 3) with weights (eq. 5), and the one home of
// the lattice's equilibrium (eq. 4), moments and equation of state, used by every kernel,
// boundary condition and diagnostic. Results are pinned to the bit: keep each expression's
// order of operations.
#include <array>

// On the lattice's small templates: the vector kernels (collide_stream.cpp) are compiled for a
// wider instruction set than their callees and only get registers if these are inlined.
#define PF_INLINE [[gnu::always_inline]] inline
// Loops over the directions unrolled, so that each direction's constants fold in.
#define PF_UNROLL _Pragma("GCC unroll 15")

namespace porefrac::lbm {

inline constexpr int kQ = 15;
inline constexpr int kE[kQ][3] = {{0, 0, 0},  {1, 0, 0},   {0, 0, 1},    {-1, 0, 0},  {0, 0, -1},
                                  {0, -1, 0}, {0, 1, 0},   {1, -1, 1},   {1, -1, -1}, {1, 1, -1},
                                  {1, 1, 1},  {-1, -1, 1}, {-1, -1, -1}, {-1, 1, -1}, {-1, 1, 1}};
inline constexpr double kW[kQ] = {2.0 / 9.0,  1.0 / 9.0,  1.0 / 9.0,  1.0 / 9.0,  1.0 / 9.0,
                                  1.0 / 9.0,  1.0 / 9.0,  1.0 / 72.0, 1.0 / 72.0, 1.0 / 72.0,
                                  1.0 / 72.0, 1.0 / 72.0, 1.0 / 72.0, 1.0 / 72.0, 1.0 / 72.0};

constexpr std::array<int, kQ> make_opposites() {
  std::array<int, kQ> opp{};
  for (int i = 0; i < kQ; ++i)
    for (int j = 0; j < kQ; ++j)
      if (kE[i][0] == -kE[j][0] && kE[i][1] == -kE[j][1] && kE[i][2] == -kE[j][2]) opp[i] = j;
  return opp;
}
inline constexpr std::array<int, kQ> kOpp = make_opposites();

inline constexpr double kCs2 = 1.0 / 3.0;  // speed of sound squared (c = 1)

// acc + e x for a velocity component e in {-1, 0, 1}, without multiplying: the same value for
// finite x when acc is not -0 (sums that start at +0), as x * 0 then leaves acc unchanged. In
// unrolled loops e is a constant and the branches vanish.
template <class T>
PF_INLINE T add_along(T acc, int e, T x) {
  return e > 0 ? acc + x : e < 0 ? acc - x : acc;
}

// e_q . v, summed over the axes in order: the sum of the three products up to the sign of a
// zero result.
template <class T>
PF_INLINE T e_dot(int q, const T v[3]) {
  T s(0);
  bool first = true;
  for (int a = 0; a < 3; ++a) {
    if (kE[q][a] == 0) continue;
    s = first ? (kE[q][a] > 0 ? v[a] : -v[a]) : add_along(s, kE[q][a], v[a]);
    first = false;
  }
  return s;
}
// a . b
template <class T>
PF_INLINE T dot(const T a[3], const T b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// Second-order equilibrium of direction q from eu = e_q.u and uu = u.u.
template <class T>
PF_INLINE T equilibrium(int q, T rho, T eu, T uu) {
  return T(kW[q]) * rho * (T(1) + T(3) * eu + T(4.5) * eu * eu - T(1.5) * uu);
}
inline double equilibrium(int q, double rho, double ux, double uy, double uz) {
  const double u[3] = {ux, uy, uz};
  return equilibrium(q, rho, e_dot(q, u), dot(u, u));
}
template <class T>
PF_INLINE void equilibria(T rho, const T u[3], T feq[kQ]) {
  const T uu = dot(u, u);
  PF_UNROLL for (int q = 0; q < kQ; ++q) feq[q] = equilibrium(q, rho, e_dot(q, u), uu);
}

// Density and momentum sum_q f_q (1, e_q), summed in direction order.
template <class T>
PF_INLINE void moments(const T* fi, T& rho, T m[3]) {
  rho = T(0);
  m[0] = m[1] = m[2] = T(0);
  PF_UNROLL for (int q = 0; q < kQ; ++q) {
    rho += fi[q];
    for (int a = 0; a < 3; ++a) m[a] = add_along(m[a], kE[q][a], fi[q]);
  }
}
template <class T>
PF_INLINE T density(const T* fi) {
  T rho = T(0);
  PF_UNROLL for (int q = 0; q < kQ; ++q) rho += fi[q];
  return rho;
}

// Equation of state p = c_s^2 (rho - 1): gauge pressure relative to the reference density 1,
// and back (3 = 1/c_s^2, exactly).
inline double gauge_pressure(double rho) {
  return kCs2 * (rho - 1.0);
}
inline double density_at_pressure(double p) {
  return 1.0 + 3.0 * p;
}
// The probes' form divides by 3 where gauge_pressure multiplies by 1/3; the two can differ in
// the last bit, so making them one would change probes.h5.
inline double probe_gauge_pressure(double rho) {
  return (rho - 1.0) / 3.0;
}

}  // namespace porefrac::lbm
