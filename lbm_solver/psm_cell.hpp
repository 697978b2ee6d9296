#pragma once
// The partially saturated collision of one cell (seed eq. 12, generalised to several
// particles as in waLBerla): out = f + (1 - B) delta_fluid + sum_p B_p Omega^s_p, with
// B = B(min(1, sum gamma_p)) and B_p = B gamma_p / sum gamma. Static solids (particle < 0)
// are at rest, and their links' loads are left unwritten (nobody reads them). A link of
// gamma 0 (a cell its particle has left, coverage.hpp) holds nothing: it is skipped, its load
// set to 0.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "coverage.hpp"
#include "lattice.hpp"

namespace porefrac::lbm {

// PSM weight B(gamma, tau), seed eq. 14; T is double or a Simd vector of them (one gamma per
// lane, the same operations in the same order).
template <class T>
inline T psm_weight(T gamma, double tau) {
  const T s(tau - 0.5);
  return gamma * s / ((T(1.0) - gamma) + s);
}

// How a cell's solid fraction weights its solid collision (fluid.lattice.solid_weight): Noble &
// Torczynski's B(gamma, tau) (the seed's, default) or the fraction itself, B = gamma.
struct SolidWeight {
  double tau = 0.8;
  bool fraction = false;
  template <class T>
  T operator()(T gamma) const {
    return fraction ? gamma : psm_weight(gamma, tau);
  }
};

// The solid collision Omega^s of a covered cell (fluid.lattice.solid_operator), with feq_s the
// equilibrium at the solid's velocity and feq_f at the fluid's:
//   bounce_back_non_equilibrium (seed eq. 13, default): (f_-q - feq_s_-q) - (f_q - feq_s_q);
//   noble_torczynski (their original, 1998):            (f_-q - f_q) + feq_s_q - feq_f_-q;
//   superposition:                     feq_s_q - f_q + (1 - 1/tau) (f_q - feq_f_q).
enum class SolidOperator { kBounceBackNonEquilibrium, kNobleTorczynski, kSuperposition };
// Their scene names, in the enum's order.
inline constexpr const char* kSolidOperatorNames[] = {"bounce_back_non_equilibrium",
                                                      "noble_torczynski", "superposition"};

// The other two operators' terms (bounce_back_term below serves the first).
template <SolidOperator Op, class F, class E>
PF_INLINE E solid_term(int q, const F* fi, const E* feq_s, const E* feq_f, E keep) {
  static_assert(Op != SolidOperator::kBounceBackNonEquilibrium);
  const int o = kOpp[q];
  if constexpr (Op == SolidOperator::kNobleTorczynski)
    return (fi[o] - fi[q]) + (feq_s[q] - feq_f[o]);
  else
    return (feq_s[q] - fi[q]) + keep * (fi[q] - feq_f[q]);
}

// The bounce-back-of-non-equilibrium term (seed eq. 13) of a direction q below its opposite:
// with the even parts of the two equilibria cancelled, Omega_q = (f_-q - f_q) + 6 w_q rho
// e_q.u_s, and Omega_-q = -Omega_q exactly. A static solid is at rest: f_-q - f_q alone. E is
// the type the term is computed in (double for single-precision populations F).
template <class E, class F>
PF_INLINE E bounce_back_term(int q, const F* fi) {
  return E(fi[kOpp[q]]) - E(fi[q]);
}
template <class E, class F>
PF_INLINE E bounce_back_term(int q, const F* fi, E rho, const E u[3]) {
  return bounce_back_term<E>(q, fi) + E(6.0 * kW[q]) * rho * e_dot(q, u);
}
// Directions below their opposite: the ones whose term bounce_back_term computes.
inline constexpr bool lower_of_pair(int q) {
  return q > 0 && q < kOpp[q];
}

// A covered cell's weight B (of its links' summed gamma, capped at 1) and that sum: link l's
// share is B gamma_l / sum, as psm_cell applies it.
struct CellWeight {
  double b_total, gamma_sum;
  double share(double gamma) const { return gamma == 0.0 ? 0.0 : b_total * gamma / gamma_sum; }
};
inline CellWeight cell_weight(const Coverage& cov, std::int32_t slot, const SolidWeight& weight) {
  double gamma_sum = 0.0;
  for (std::uint32_t l = cov.begin[slot]; l < cov.begin[slot + 1]; ++l)
    gamma_sum += cov.links[l].gamma;
  return {weight(std::min(1.0, gamma_sum)), gamma_sum};
}

// Velocity of a link's solid at the cell centre (lattice units): rest for a static solid.
inline void link_solid_velocity(const Link& link, const std::vector<ParticleMotion>& p,
                                const double centre[3], double vs[3]) {
  vs[0] = vs[1] = vs[2] = 0.0;
  if (link.particle < 0) return;
  const ParticleMotion& m = p[link.particle];
  double r[3];
  for (int a = 0; a < 3; ++a) r[a] = centre[a] - m.x[a];
  vs[0] = m.v[0] + m.w[1] * r[2] - m.w[2] * r[1];
  vs[1] = m.v[1] + m.w[2] * r[0] - m.w[0] * r[2];
  vs[2] = m.v[2] + m.w[0] * r[1] - m.w[1] * r[0];
}

// A moving link's load from the momentum mom the fluid gained there: force -mom at the cell
// centre, torque about the particle's centre.
template <class Load>
inline void set_link_load(const double mom[3], const ParticleMotion& m, const double centre[3],
                          Load& L) {
  double r[3];
  for (int a = 0; a < 3; ++a) r[a] = centre[a] - m.x[a];
  for (int a = 0; a < 3; ++a) L.force[a] = -mom[a];
  L.torque[0] = r[1] * L.force[2] - r[2] * L.force[1];
  L.torque[1] = r[2] * L.force[0] - r[0] * L.force[2];
  L.torque[2] = r[0] * L.force[1] - r[1] * L.force[0];
}

// links: the cell's n_links links; load_of: theirs (Coverage::load_of), where their loads go.
template <SolidOperator Op, class T, class Load>
inline void psm_cell(const T* fi, const T* delta, T rho, const T u[3], const SolidWeight& weight,
                     const Link* links, const std::uint32_t* load_of, std::size_t n_links,
                     const std::vector<ParticleMotion>& p, const double centre[3], Load* loads,
                     T* out) {
  double feq_f[kQ];
  if constexpr (Op != SolidOperator::kBounceBackNonEquilibrium)
    PF_UNROLL for (int q = 0; q < kQ; ++q) feq_f[q] = equilibrium(q, rho, u[0], u[1], u[2]);
  const double keep = 1.0 - 1.0 / weight.tau;
  double gamma_sum = 0.0;
  for (std::size_t l = 0; l < n_links; ++l) gamma_sum += links[l].gamma;
  const double b_total = weight(std::min(1.0, gamma_sum));
  PF_UNROLL for (int q = 0; q < kQ; ++q) out[q] = fi[q] + static_cast<T>(1.0 - b_total) * delta[q];
  for (std::size_t l = 0; l < n_links; ++l) {
    const bool moving = links[l].particle >= 0;  // a static solid's load goes nowhere
    if (links[l].gamma == 0.0) {
      if (moving) loads[load_of[l]] = Load{};
      continue;
    }
    double vs[3];
    link_solid_velocity(links[l], p, centre, vs);
    const double b = b_total * links[l].gamma / gamma_sum;
    double mom[3] = {0.0, 0.0, 0.0};
    if constexpr (Op == SolidOperator::kBounceBackNonEquilibrium) {
      PF_UNROLL for (int q = 0; q < kQ; ++q) {
        if (!lower_of_pair(q)) continue;
        const double omega_s =
            b * (moving ? bounce_back_term<double>(q, fi, static_cast<double>(rho), vs)
                        : bounce_back_term<double>(q, fi));
        out[q] += static_cast<T>(omega_s);
        out[kOpp[q]] -= static_cast<T>(omega_s);
        if (moving)  // Omega_q e_q + Omega_-q e_-q
          for (int a = 0; a < 3; ++a) mom[a] = add_along(mom[a], kE[q][a], 2.0 * omega_s);
      }
    } else {
      double feq_s[kQ];
      PF_UNROLL for (int q = 0; q < kQ; ++q) feq_s[q] = equilibrium(q, rho, vs[0], vs[1], vs[2]);
      PF_UNROLL for (int q = 0; q < kQ; ++q) {
        const double omega_s = b * solid_term<Op>(q, fi, feq_s, feq_f, keep);
        out[q] += static_cast<T>(omega_s);
        if (moving)
          for (int a = 0; a < 3; ++a) mom[a] = add_along(mom[a], kE[q][a], omega_s);
      }
    }
    if (moving) set_link_load(mom, p[links[l].particle], centre, loads[load_of[l]]);
  }
}

}  // namespace porefrac::lbm
