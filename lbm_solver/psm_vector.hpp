#pragma once
// The partially saturated collision of psm_cell.hpp on the W cells of one vector of a double
// lattice, with the same operations per lane in the same order, so the same bits. A cell's
// links are its static solids' (sorted first) and then its particles'. The static links go
// first, one round per link on all lanes at once; at rest their bounce-back term is f_-q - f_q,
// and their loads go nowhere. Then the particles' links, one round each (lanes without that
// link, or whose link has gamma 0, keep their value); a round whose lanes all belong to one
// particle computes that particle's velocities and loads as vectors. Uncovered lanes get the
// fluid update (B = 0).
// Only for functions compiled for a vector instruction set (see simd.hpp).
#include <cstdint>
#include <vector>

#include "collide_stream.hpp"
#include "psm_cell.hpp"
#include "simd.hpp"

namespace porefrac::lbm {

// The velocities v + w x (centre - x) of one particle at the lanes' cell centres, and r =
// centre - x, as link_solid_velocity computes them lane by lane.
template <int W>
PF_INLINE void particle_velocity(const ParticleMotion& m, const Simd<double, W> centre[3],
                                 Simd<double, W> r[3], Simd<double, W> vs[3]) {
  using V = Simd<double, W>;
  for (int a = 0; a < 3; ++a) r[a] = centre[a] - V(m.x[a]);
  vs[0] = V(m.v[0]) + V(m.w[1]) * r[2] - V(m.w[2]) * r[1];
  vs[1] = V(m.v[1]) + V(m.w[2]) * r[0] - V(m.w[0]) * r[2];
  vs[2] = V(m.v[2]) + V(m.w[0]) * r[1] - V(m.w[1]) * r[0];
}

// Cells c0 .. c0 + W - 1, lattice coordinates (i0 + l, j, k); fi, delta, rho, u_fluid from their
// fluid update; out gets their new populations and loads the covered moving links' loads (at
// Coverage::load_of). Op: the solid operator (psm_cell.hpp).
template <SolidOperator Op, int W>
PF_INLINE void psm_vector(const Simd<double, W>* fi, const Simd<double, W>* delta,
                          Simd<double, W> rho, const Simd<double, W>* u_fluid, std::size_t c0,
                          int i0, int j, int k, const Coverage& cov,
                          const std::vector<ParticleMotion>& p, const SolidWeight& weight,
                          LinkLoad* loads, Simd<double, W>* out) {
  using V = Simd<double, W>;
  V feq_f[kQ];
  if constexpr (Op != SolidOperator::kBounceBackNonEquilibrium) {
    const V uu_f = dot(u_fluid, u_fluid);
    PF_UNROLL for (int q = 0; q < kQ; ++q) feq_f[q] = equilibrium(q, rho, e_dot(q, u_fluid), uu_f);
  }
  const V keep(1.0 - 1.0 / weight.tau);
  std::uint32_t first[W];
  int n_static[W], n_moving[W], static_rounds = 0, moving_rounds = 0;
  double gamma_sum[W], gamma_capped[W];
  for (int l = 0; l < W; ++l) {
    const std::int32_t s = cov.slot[c0 + l];
    const int n = s < 0 ? 0 : static_cast<int>(cov.begin[s + 1] - cov.begin[s]);
    first[l] = s < 0 ? 0 : cov.begin[s];
    gamma_sum[l] = 0.0;
    n_static[l] = 0;
    for (int q = 0; q < n; ++q) {
      const Link& link = cov.links[first[l] + q];
      gamma_sum[l] += link.gamma;
      n_static[l] += link.particle < 0;
      if (link.gamma == 0.0 && link.particle >= 0) loads[cov.load_of[first[l] + q]] = LinkLoad{};
    }
    n_moving[l] = n - n_static[l];
    gamma_capped[l] = std::min(1.0, gamma_sum[l]);
    static_rounds = std::max(static_rounds, n_static[l]);
    moving_rounds = std::max(moving_rounds, n_moving[l]);
  }
  // On all lanes at once (0 where a lane has no link, as B(0) = 0).
  const V b_total = weight(V::load(gamma_capped)), share = V(1.0) - b_total;
  PF_UNROLL for (int q = 0; q < kQ; ++q) out[q] = fi[q] + share * delta[q];
  // Lane l's weight of its link `at(l)` where has[l], else 0 (b = 0 where a lane has no link).
  auto link_weight = [&](const bool(&has)[W], auto at) __attribute__((always_inline)) {
    double link_gamma[W], sum[W];
    for (int l = 0; l < W; ++l) {
      link_gamma[l] = has[l] ? cov.links[at(l)].gamma : 0.0;
      sum[l] = has[l] ? gamma_sum[l] : 1.0;
    }
    return b_total * V::load(link_gamma) / V::load(sum);
  };
  // Adds a link's term of direction q on the lanes that have the link, and its negative to the
  // opposite direction (Omega_-q = -Omega_q for the bounce-back operator).
  auto add_pair = [&](const bool(&has)[W], int q, V omega_s) __attribute__((always_inline)) {
    out[q] = select(has, out[q] + omega_s, out[q]);
    out[kOpp[q]] = select(has, out[kOpp[q]] - omega_s, out[kOpp[q]]);
  };
  if (static_rounds > 0) {
    V feq_s[kQ];  // equilibrium(q, rho, 0, 0) = w_q rho (1 + 0) exactly
    if constexpr (Op != SolidOperator::kBounceBackNonEquilibrium)
      PF_UNROLL for (int q = 0; q < kQ; ++q) feq_s[q] = V(kW[q]) * rho;
    for (int n = 0; n < static_rounds; ++n) {
      bool has[W];
      for (int l = 0; l < W; ++l) has[l] = n < n_static[l];
      const V bv = link_weight(has, [&](int l) { return first[l] + n; });
      if constexpr (Op == SolidOperator::kBounceBackNonEquilibrium) {
        PF_UNROLL for (int q = 0; q < kQ; ++q) {
          if (lower_of_pair(q)) add_pair(has, q, bv * bounce_back_term<V>(q, fi));
        }
      } else {
        PF_UNROLL for (int q = 0; q < kQ; ++q) {
          out[q] = select(has, out[q] + bv * solid_term<Op>(q, fi, feq_s, feq_f, keep), out[q]);
        }
      }
    }
  }
  if (moving_rounds == 0) return;
  V centre[3];
  {
    double cx[W];
    for (int l = 0; l < W; ++l) cx[l] = i0 + l + 0.5;
    centre[0] = V::load(cx);
    centre[1] = V(j + 0.5);
    centre[2] = V(k + 0.5);
  }
  // Round n takes each lane's n-th moving link of gamma > 0 (links of gamma 0 hold nothing):
  // next[l] is that link, end[l] the end of the lane's links.
  std::uint32_t next[W], end[W];
  bool has[W];
  for (int l = 0; l < W; ++l) {
    next[l] = first[l] + n_static[l];
    end[l] = next[l] + n_moving[l];
    has[l] = false;
  }
  for (int n = 0; n < moving_rounds; ++n) {
    std::int32_t who = -1;  // the round's particle, or -2 if its lanes have several
    for (int l = 0; l < W; ++l) {
      next[l] += has[l];
      while (next[l] < end[l] && cov.links[next[l]].gamma == 0.0) ++next[l];
      has[l] = next[l] < end[l];
      if (!has[l]) continue;
      const std::int32_t particle = cov.links[next[l]].particle;
      who = who == -1 || who == particle ? particle : -2;
    }
    if (who == -1) break;
    auto at = [&](int l) { return next[l]; };
    const V bv = link_weight(has, at);
    V u[3], r[3];
    if (who >= 0) {
      particle_velocity(p[who], centre, r, u);
    } else {
      double vs[3][W];
      for (int l = 0; l < W; ++l) {
        double v[3] = {0.0, 0.0, 0.0}, c[3] = {i0 + l + 0.5, j + 0.5, k + 0.5};
        if (has[l]) link_solid_velocity(cov.links[at(l)], p, c, v);
        for (int a = 0; a < 3; ++a) vs[a][l] = v[a];
      }
      for (int a = 0; a < 3; ++a) u[a] = V::load(vs[a]);
    }
    V mom[3] = {V(0.0), V(0.0), V(0.0)};
    if constexpr (Op == SolidOperator::kBounceBackNonEquilibrium) {
      PF_UNROLL for (int q = 0; q < kQ; ++q) {
        if (!lower_of_pair(q)) continue;
        const V omega_s = bv * bounce_back_term<V>(q, fi, rho, u);
        add_pair(has, q, omega_s);
        for (int a = 0; a < 3; ++a) mom[a] = add_along(mom[a], kE[q][a], V(2.0) * omega_s);
      }
    } else {
      const V uu = dot(u, u);
      V feq_s[kQ];
      PF_UNROLL for (int q = 0; q < kQ; ++q) feq_s[q] = equilibrium(q, rho, e_dot(q, u), uu);
      PF_UNROLL for (int q = 0; q < kQ; ++q) {
        const V omega_s = bv * solid_term<Op>(q, fi, feq_s, feq_f, keep);
        out[q] = select(has, out[q] + omega_s, out[q]);
        for (int a = 0; a < 3; ++a) mom[a] = add_along(mom[a], kE[q][a], omega_s);
      }
    }
    if (who >= 0) {  // set_link_load on all lanes: force -mom, torque r x force
      const V f[3] = {-mom[0], -mom[1], -mom[2]};
      const V t[3] = {r[1] * f[2] - r[2] * f[1], r[2] * f[0] - r[0] * f[2],
                      r[0] * f[1] - r[1] * f[0]};
      double fs[3][W], ts[3][W];
      for (int a = 0; a < 3; ++a) {
        f[a].store(fs[a]);
        t[a].store(ts[a]);
      }
      for (int l = 0; l < W; ++l) {
        if (!has[l]) continue;
        LinkLoad& L = loads[cov.load_of[at(l)]];
        for (int a = 0; a < 3; ++a) {
          L.force[a] = fs[a][l];
          L.torque[a] = ts[a][l];
        }
      }
      continue;
    }
    double m[3][W];
    for (int a = 0; a < 3; ++a) mom[a].store(m[a]);
    for (int l = 0; l < W; ++l) {
      if (!has[l]) continue;
      const double lane_mom[3] = {m[0][l], m[1][l], m[2][l]},
                   c[3] = {i0 + l + 0.5, j + 0.5, k + 0.5};
      set_link_load(lane_mom, p[cov.links[at(l)].particle], c, loads[cov.load_of[at(l)]]);
    }
  }
}

}  // namespace porefrac::lbm
