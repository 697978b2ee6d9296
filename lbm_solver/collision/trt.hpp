#pragma once
// Two-relaxation-time collision (Ginzburg): the even part of f - feq relaxes at 1/tau, the odd
// part at a rate set by the magic parameter. Scene name "trt"; reads fluid.lattice.trt_magic.
#include <array>
#include <sstream>
#include <string>

#include "collision/operator.hpp"

namespace porefrac::lbm {

struct Trt {
  static constexpr const char* kName = "trt";
  static constexpr std::array<const char*, 1> kKeys{"trt_magic"};

  // Lambda = (1/w+ - 1/2)(1/w- - 1/2); 3/16 puts half-way bounce-back walls exactly on the
  // Poiseuille solution.
  double magic = 3.0 / 16.0;

  template <class Reader>
  static Trt read(const Reader& lattice) {
    const double magic = lattice.number(kKeys[0], Trt{}.magic);
    if (magic <= 0.0) lattice.fail(kKeys[0], "must be > 0");
    return {magic};
  }
  double omega_minus(double tau) const { return 1.0 / (0.5 + magic / (tau - 0.5)); }
  std::string describe(double tau) const {
    std::ostringstream s;
    s << "TRT magic " << magic << ", omega- = " << omega_minus(tau);
    return s.str();
  }

  template <class T>
  struct Rates {
    T omega_plus, omega_minus;
  };
  template <class T>
  PF_INLINE Rates<T> rates(double tau) const {
    return {static_cast<T>(1.0 / tau), static_cast<T>(omega_minus(tau))};
  }

  template <class T, bool Forced>
  PF_INLINE static void delta(const T* fi, T rho, const T u[3], const T accel[3], const Rates<T>& r,
                              T* delta) {
    T feq[kQ], src[kQ];
    equilibria(rho, u, feq);
    guo_source<T, Forced>(rho, u, accel, r.omega_plus, r.omega_minus, src);
    PF_UNROLL for (int q = 0; q < kQ; ++q) {
      const int o = kOpp[q];
      const T plus = T(0.5) * ((fi[q] + fi[o]) - (feq[q] + feq[o]));
      const T minus = T(0.5) * ((fi[q] - fi[o]) - (feq[q] - feq[o]));
      delta[q] = -r.omega_plus * plus - r.omega_minus * minus + src[q];
    }
  }
};

}  // namespace porefrac::lbm
