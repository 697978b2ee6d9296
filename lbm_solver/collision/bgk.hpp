#pragma once
// BGK collision (seed eq. 1): every population relaxes towards equilibrium at 1/tau.
// Scene name "bgk"; reads no key of [fluid.lattice].
#include <array>
#include <sstream>
#include <string>

#include "collision/operator.hpp"

namespace porefrac::lbm {

struct Bgk {
  static constexpr const char* kName = "bgk";
  static constexpr std::array<const char*, 0> kKeys{};

  template <class Reader>
  static Bgk read(const Reader&) {
    return {};
  }
  std::string describe(double tau) const {
    std::ostringstream s;
    s << "BGK, omega = 1/tau = " << 1.0 / tau;
    return s.str();
  }

  template <class T>
  struct Rates {
    T omega;
  };
  template <class T>
  PF_INLINE Rates<T> rates(double tau) const {
    return {static_cast<T>(1.0 / tau)};
  }

  template <class T, bool Forced>
  PF_INLINE static void delta(const T* fi, T rho, const T u[3], const T accel[3], const Rates<T>& r,
                              T* delta) {
    T feq[kQ], src[kQ];
    equilibria(rho, u, feq);
    guo_source<T, Forced>(rho, u, accel, r.omega, r.omega, src);
    PF_UNROLL for (int q = 0; q < kQ; ++q) delta[q] = -r.omega * (fi[q] - feq[q]) + src[q];
  }
};

}  // namespace porefrac::lbm
