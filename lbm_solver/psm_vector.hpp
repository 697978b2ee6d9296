#pragma once
// The partially saturated collision of psm_cell.hpp on the W cells of one vector of a double
// lattice, with the same operations per lane in the same order, so the same bits: a cell's
// first link is done in every lane at once, then its second, and so on (lanes without that
// link keep their value). Uncovered lanes get the fluid update (B = 0). Only for functions
// compiled for a vector instruction set (see simd.hpp).
#include <cstdint>
#include <vector>

#include "collide_stream.hpp"
#include "psm_cell.hpp"
#include "simd.hpp"

namespace porefrac::lbm {

// Cells c0 .. c0 + W - 1, lattice coordinates (i0 + l, j, k); fi, delta, rho from their fluid
// update; out gets their new populations and loads the covered links' loads.
template <int W>
PF_INLINE void psm_vector(const Simd<double, W>* fi, const Simd<double, W>* delta,
                          Simd<double, W> rho, std::size_t c0, int i0, int j, int k,
                          const Coverage& cov, const std::vector<ParticleMotion>& p, double tau,
                          LinkLoad* loads, Simd<double, W>* out) {
  using V = Simd<double, W>;
  std::uint32_t first[W];
  int n_links[W], rounds = 0;
  double gamma_sum[W], gamma_capped[W];
  for (int l = 0; l < W; ++l) {
    const std::int32_t s = cov.slot[c0 + l];
    n_links[l] = s < 0 ? 0 : static_cast<int>(cov.begin[s + 1] - cov.begin[s]);
    first[l] = s < 0 ? 0 : cov.begin[s];
    gamma_sum[l] = 0.0;
    for (int n = 0; n < n_links[l]; ++n) gamma_sum[l] += cov.links[first[l] + n].gamma;
    gamma_capped[l] = std::min(1.0, gamma_sum[l]);
    rounds = std::max(rounds, n_links[l]);
  }
  // On all lanes at once (0 where a lane has no link, as B(0) = 0).
  const V b_total = psm_weight(V::load(gamma_capped), tau), share = V(1.0) - b_total;
  PF_UNROLL for (int q = 0; q < kQ; ++q) out[q] = fi[q] + share * delta[q];
  double centre[W][3];
  for (int l = 0; l < W; ++l) {
    centre[l][0] = i0 + l + 0.5;
    centre[l][1] = j + 0.5;
    centre[l][2] = k + 0.5;
  }
  for (int n = 0; n < rounds; ++n) {
    bool has[W];
    double link_gamma[W], sum[W], vs[3][W];
    for (int l = 0; l < W; ++l) {
      has[l] = n < n_links[l];
      double v[3] = {0.0, 0.0, 0.0};
      link_gamma[l] = 0.0;  // b = 0 where the lane has no n-th link
      sum[l] = 1.0;
      if (has[l]) {
        const Link& link = cov.links[first[l] + n];
        link_solid_velocity(link, p, centre[l], v);
        link_gamma[l] = link.gamma;
        sum[l] = gamma_sum[l];
      }
      for (int a = 0; a < 3; ++a) vs[a][l] = v[a];
    }
    const V bv = b_total * V::load(link_gamma) / V::load(sum);
    const V u[3] = {V::load(vs[0]), V::load(vs[1]), V::load(vs[2])};
    const V uu = dot(u, u);
    V feq_s[kQ], mom[3] = {V(0.0), V(0.0), V(0.0)};
    PF_UNROLL for (int q = 0; q < kQ; ++q) feq_s[q] = equilibrium(q, rho, e_dot(q, u), uu);
    PF_UNROLL for (int q = 0; q < kQ; ++q) {
      const int o = kOpp[q];
      const V omega_s = bv * ((fi[o] - feq_s[o]) - (fi[q] - feq_s[q]));
      out[q] = select(has, out[q] + omega_s, out[q]);
      for (int a = 0; a < 3; ++a) mom[a] += omega_s * V(kE[q][a]);
    }
    double m[3][W];
    for (int a = 0; a < 3; ++a) mom[a].store(m[a]);
    for (int l = 0; l < W; ++l) {
      if (!has[l]) continue;
      const std::uint32_t at = first[l] + n;
      const std::int32_t particle = cov.links[at].particle;
      if (particle < 0) continue;  // a static solid's load goes nowhere
      const double lane_mom[3] = {m[0][l], m[1][l], m[2][l]};
      set_link_load(lane_mom, p[particle], centre[l], loads[at]);
    }
  }
}

}  // namespace porefrac::lbm
