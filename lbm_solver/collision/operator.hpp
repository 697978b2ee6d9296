#pragma once
// What every collision operator shares: the fluid velocity with Guo's half-force shift and
// Guo's forcing term split into its even and odd parts (Guo, Zheng & Shi 2002); and the
// interface one operator implements (one header per operator, listed in collision/registry.hpp).
//
// An operator Op is a struct holding its parameters, with
//   static constexpr const char* kName;             its name in fluid.lattice.collision
//   static constexpr std::array<const char*, N> kKeys;  the [fluid.lattice] keys it reads
//   template <class Reader> static Op read(const Reader& lattice);
//                                  reads and checks them (Reader: scene::TableReader)
//   std::string describe(double tau) const;        one line for the log
//   template <class T> struct Rates;               its constants for one run, from
//   template <class T> Rates<T> rates(double tau) const;
//   template <class T, bool Forced> static void delta(const T* f, T rho, const T u[3],
//                                     const T accel[3], const Rates<T>& r, T* delta);
//                                  the change of a fluid cell's populations, used by the bulk
//                                  loop and by the partially saturated cells
#include "lattice.hpp"

namespace porefrac::lbm {

// u = (m + rho a / 2) / rho.
template <class T, bool Forced>
PF_INLINE void fluid_velocity(T rho, const T m[3], const T accel[3], T u[3]) {
  const T inv = T(1) / rho;
  for (int a = 0; a < 3; ++a) u[a] = (Forced ? m[a] + T(0.5) * rho * accel[a] : m[a]) * inv;
}

// Guo's source for force density rho a; its even part relaxes with omega_even, its odd part
// with omega_odd. Zero without a force (still added, so the sum is the same expression).
template <class T, bool Forced>
PF_INLINE void guo_source(T rho, const T u[3], const T accel[3], T omega_even, T omega_odd,
                          T src[kQ]) {
  PF_UNROLL for (int q = 0; q < kQ; ++q) src[q] = T(0);
  if constexpr (Forced) {
    const T F[3] = {rho * accel[0], rho * accel[1], rho * accel[2]};
    const T uF = dot(u, F);
    PF_UNROLL for (int q = 0; q < kQ; ++q) {
      const T eu = e_dot(q, u);
      const T eF = e_dot(q, F);
      src[q] = T(kW[q]) * ((T(1) - T(0.5) * omega_even) * (T(9) * eu * eF - T(3) * uF) +
                           (T(1) - T(0.5) * omega_odd) * T(3) * eF);
    }
  }
}

}  // namespace porefrac::lbm
