#include "collide_stream.hpp"

#include <algorithm>
#include <variant>

namespace porefrac::lbm {
namespace {

template <class T>
bool in_band(T rho, const T u[3]) {
  const T uu = dot(u, u);
  return rho > T(kMinDensity) && rho < T(kMaxDensity) && uu < T(kMaxSpeed * kMaxSpeed);
}

// The operator's constants and the body force for one update.
template <class T, class Op>
struct Kernel {
  typename Op::template Rates<T> rates;
  T accel[3];
};

// A row of cells with no solid: branch-free, vectorised along x.
template <class T, class Op, bool Forced>
bool fluid_row(Grid<T>& g, std::size_t c0, const Kernel<T, Op>& r) {
  const T* __restrict src[kQ];
  T* __restrict dst[kQ];
  for (int q = 0; q < kQ; ++q) {
    src[q] = g.f.data() + q * g.cells + c0 - g.offset[q];
    dst[q] = g.next.data() + q * g.cells + c0;
  }
  int ok = 1;
#pragma omp simd reduction(& : ok)
  for (int x = 0; x < g.nx; ++x) {
    T fi[kQ], delta[kQ], rho, m[3], u[3];
    for (int q = 0; q < kQ; ++q) fi[q] = src[q][x];
    moments(fi, rho, m);
    fluid_velocity<T, Forced>(rho, m, r.accel, u);
    ok &= in_band(rho, u);
    Op::template delta<T, Forced>(fi, rho, u, r.accel, r.rates, delta);
    for (int q = 0; q < kQ; ++q) dst[q][x] = fi[q] + delta[q];
  }
  return ok != 0;
}

// A row that holds partially saturated cells: cell by cell.
template <class T, class Op, bool Forced>
bool mixed_row(Grid<T>& g, int j, int k, const Kernel<T, Op>& r, double tau, const Coverage& cov,
               const std::vector<ParticleMotion>& p, std::vector<LinkLoad>& loads) {
  bool ok = true;
  std::size_t c = g.index(0, j, k);
  for (int i = 0; i < g.nx; ++i, ++c) {
    T fi[kQ], delta[kQ], rho, m[3], u[3];
    for (int q = 0; q < kQ; ++q) fi[q] = g.f[q * g.cells + c - g.offset[q]];
    moments(fi, rho, m);
    fluid_velocity<T, Forced>(rho, m, r.accel, u);
    ok = ok && in_band(rho, u);
    Op::template delta<T, Forced>(fi, rho, u, r.accel, r.rates, delta);
    const std::int32_t s = cov.slot[c];
    T out[kQ];
    if (s < 0) {
      for (int q = 0; q < kQ; ++q) out[q] = fi[q] + delta[q];
    } else {
      const double centre[3] = {i + 0.5, j + 0.5, k + 0.5};
      const std::uint32_t b = cov.begin[s];
      psm_cell(fi, delta, rho, tau, &cov.links[b], cov.begin[s + 1] - b, p, centre, &loads[b], out);
    }
    for (int q = 0; q < kQ; ++q) g.next[q * g.cells + c] = out[q];
  }
  return ok;
}

template <class T, class Op, bool Forced>
bool update(Grid<T>& g, const Kernel<T, Op>& r, double tau, const Coverage& cov,
            const std::vector<ParticleMotion>& p, std::vector<LinkLoad>& loads) {
  bool healthy = true;
  const bool any_solid = !cov.links.empty();
#pragma omp parallel for collapse(2) schedule(static) reduction(&& : healthy)
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const bool ok = any_solid && cov.row_has_solid[j + g.ny * k]
                          ? mixed_row<T, Op, Forced>(g, j, k, r, tau, cov, p, loads)
                          : fluid_row<T, Op, Forced>(g, g.index(0, j, k), r);
      healthy = healthy && ok;
    }
  g.swap();
  return healthy;
}

}  // namespace

template <class T>
StepResult collide_stream(Grid<T>& g, const UpdateOptions& opt, const Coverage& cov,
                          const std::vector<ParticleMotion>& p, std::vector<LinkLoad>& loads) {
  loads.resize(cov.links.size());
  const bool forced = opt.accel[0] != 0.0 || opt.accel[1] != 0.0 || opt.accel[2] != 0.0;
  // One instantiation of the kernels per operator of the registry (and with or without force).
  const bool ok = std::visit(
      [&]<class Op>(const Op& op) {
        const Kernel<T, Op> r{op.template rates<T>(opt.tau),
                              {static_cast<T>(opt.accel[0]), static_cast<T>(opt.accel[1]),
                               static_cast<T>(opt.accel[2])}};
        return forced ? update<T, Op, true>(g, r, opt.tau, cov, p, loads)
                      : update<T, Op, false>(g, r, opt.tau, cov, p, loads);
      },
      opt.collision);
  return StepResult{ok};
}

template StepResult collide_stream(Grid<float>&, const UpdateOptions&, const Coverage&,
                                   const std::vector<ParticleMotion>&, std::vector<LinkLoad>&);
template StepResult collide_stream(Grid<double>&, const UpdateOptions&, const Coverage&,
                                   const std::vector<ParticleMotion>&, std::vector<LinkLoad>&);

void sum_loads(const Coverage& cov, const std::vector<LinkLoad>& loads, std::size_t n_particles,
               std::vector<LinkLoad>& per_particle) {
  per_particle.assign(n_particles, LinkLoad{{0, 0, 0}, {0, 0, 0}});
  for (std::size_t l = 0; l < cov.links.size(); ++l) {
    if (cov.links[l].particle < 0) continue;
    LinkLoad& t = per_particle[cov.links[l].particle];
    for (int a = 0; a < 3; ++a) {
      t.force[a] += loads[l].force[a];
      t.torque[a] += loads[l].torque[a];
    }
  }
}

void average_loads(const std::vector<LinkLoad>& a, const std::vector<LinkLoad>& b,
                   std::vector<LinkLoad>& out) {
  out.resize(a.size());
  for (std::size_t p = 0; p < a.size(); ++p)
    for (int k = 0; k < 3; ++k) {
      out[p].force[k] = 0.5 * (a[p].force[k] + b[p].force[k]);
      out[p].torque[k] = 0.5 * (a[p].torque[k] + b[p].torque[k]);
    }
}

}  // namespace porefrac::lbm
