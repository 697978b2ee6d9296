#include "collide_stream.hpp"

#include <algorithm>
#include <atomic>
#include <variant>

#include "simd.hpp"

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

// Cells x0 <= x < x1 of a row with no solid: branch-free, vectorised along x.
template <class T, class Op, bool Forced>
bool fluid_cells(Grid<T>& g, std::size_t c0, int x0, int x1, const Kernel<T, Op>& r) {
  const T* __restrict src[kQ];
  T* __restrict dst[kQ];
  PF_UNROLL for (int q = 0; q < kQ; ++q) {
    src[q] = g.f.data() + q * g.cells + c0 - g.offset[q];
    dst[q] = g.next.data() + q * g.cells + c0;
  }
  int ok = 1;
#pragma omp simd reduction(& : ok)
  for (int x = x0; x < x1; ++x) {
    T fi[kQ], delta[kQ], rho, m[3], u[3];
    PF_UNROLL for (int q = 0; q < kQ; ++q) fi[q] = src[q][x];
    moments(fi, rho, m);
    fluid_velocity<T, Forced>(rho, m, r.accel, u);
    ok &= in_band(rho, u);
    Op::template delta<T, Forced>(fi, rho, u, r.accel, r.rates, delta);
    PF_UNROLL for (int q = 0; q < kQ; ++q) dst[q][x] = fi[q] + delta[q];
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
    PF_UNROLL for (int q = 0; q < kQ; ++q) fi[q] = g.f[q * g.cells + c - g.offset[q]];
    moments(fi, rho, m);
    fluid_velocity<T, Forced>(rho, m, r.accel, u);
    ok = ok && in_band(rho, u);
    Op::template delta<T, Forced>(fi, rho, u, r.accel, r.rates, delta);
    const std::int32_t s = cov.slot[c];
    T out[kQ];
    if (s < 0) {
      PF_UNROLL for (int q = 0; q < kQ; ++q) out[q] = fi[q] + delta[q];
    } else {
      const double centre[3] = {i + 0.5, j + 0.5, k + 0.5};
      const std::uint32_t b = cov.begin[s];
      psm_cell(fi, delta, rho, tau, &cov.links[b], cov.begin[s + 1] - b, p, centre, &loads[b], out);
    }
    PF_UNROLL for (int q = 0; q < kQ; ++q) g.next[q * g.cells + c] = out[q];
  }
  return ok;
}

// fluid_cells on V::kWidth cells at a time: the same expressions on vectors, so the same bits.
// Rows start on a cache line (see Grid), so every whole vector is stored bypassing the caches
// (no read for ownership of next: 240 B per double update instead of 360); the last
// nx mod W cells go through fluid_cells, into a cache line no streamed store touches (a line
// written both ways is flushed and re-read, which costs more than the streaming saves).
template <class V, class T, class Op, bool Forced>
[[gnu::always_inline]] inline bool simd_row(Grid<T>& g, std::size_t c0, const Op& op, double tau,
                                            const Kernel<T, Op>& r) {
  constexpr int W = V::kWidth;
  const typename Op::template Rates<V> rates = op.template rates<V>(tau);
  const V accel[3] = {V(r.accel[0]), V(r.accel[1]), V(r.accel[2])};
  const T* src[kQ];
  T* dst[kQ];
  PF_UNROLL for (int q = 0; q < kQ; ++q) {
    src[q] = g.f.data() + q * g.cells + c0 - g.offset[q];
    dst[q] = g.next.data() + q * g.cells + c0;
  }
  constexpr unsigned kAll = (1u << W) - 1;
  unsigned ok = kAll;
  const int whole = g.nx / W * W;
  for (int x = 0; x < whole; x += W) {
    V fi[kQ], delta[kQ], rho, m[3], u[3];
    PF_UNROLL for (int q = 0; q < kQ; ++q) fi[q] = V::load(src[q] + x);
    moments(fi, rho, m);
    fluid_velocity<V, Forced>(rho, m, accel, u);
    const V uu = dot(u, u);
    ok &= in_range(rho, T(kMinDensity), T(kMaxDensity), uu, T(kMaxSpeed * kMaxSpeed));
    Op::template delta<V, Forced>(fi, rho, u, accel, rates, delta);
    PF_UNROLL for (int q = 0; q < kQ; ++q) stream(dst[q] + x, fi[q] + delta[q]);
  }
  __builtin_ia32_sfence();  // the streamed stores are visible before the step ends
  const bool tail_ok = fluid_cells<T, Op, Forced>(g, c0, whole, g.nx, r);
  return ok == kAll && tail_ok;
}

// The vector rows, one per instruction set; chosen at run time (see row_kind).
template <class T, class Op, bool Forced>
[[gnu::target("avx512f,avx512dq"), gnu::flatten]] bool fluid_row_avx512(Grid<T>& g, std::size_t c0,
                                                                        const Op& op, double tau,
                                                                        const Kernel<T, Op>& r) {
  return simd_row<Simd<T, 64 / sizeof(T)>, T, Op, Forced>(g, c0, op, tau, r);
}
template <class T, class Op, bool Forced>
[[gnu::target("avx2"), gnu::flatten]] bool fluid_row_avx2(Grid<T>& g, std::size_t c0, const Op& op,
                                                          double tau, const Kernel<T, Op>& r) {
  return simd_row<Simd<T, 32 / sizeof(T)>, T, Op, Forced>(g, c0, op, tau, r);
}

// 2: AVX-512 (F and DQ), 1: AVX2 (neither enables FMA, which would change the rounding), 0: the
// compiler's vectorisation of fluid_cells.
std::atomic<bool> vector_rows{true};

int row_kind() {
  if (!vector_rows.load(std::memory_order_relaxed)) return 0;
  static const int isa = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") ? 2
                         : __builtin_cpu_supports("avx2")                                        ? 1
                                                          : 0;
  return isa;
}

template <class T, class Op, bool Forced>
bool update(Grid<T>& g, const Kernel<T, Op>& r, const Op& op, double tau, const Coverage& cov,
            const std::vector<ParticleMotion>& p, std::vector<LinkLoad>& loads) {
  bool healthy = true;
  const bool any_solid = !cov.links.empty();
  const int kind = row_kind();
#pragma omp parallel for collapse(2) schedule(static) reduction(&& : healthy)
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      bool ok;
      if (any_solid && cov.row_has_solid[j + g.ny * k])
        ok = mixed_row<T, Op, Forced>(g, j, k, r, tau, cov, p, loads);
      else if (kind == 2)
        ok = fluid_row_avx512<T, Op, Forced>(g, g.index(0, j, k), op, tau, r);
      else if (kind == 1)
        ok = fluid_row_avx2<T, Op, Forced>(g, g.index(0, j, k), op, tau, r);
      else
        ok = fluid_cells<T, Op, Forced>(g, g.index(0, j, k), 0, g.nx, r);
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
        return forced ? update<T, Op, true>(g, r, op, opt.tau, cov, p, loads)
                      : update<T, Op, false>(g, r, op, opt.tau, cov, p, loads);
      },
      opt.collision);
  return StepResult{ok};
}

template StepResult collide_stream(Grid<float>&, const UpdateOptions&, const Coverage&,
                                   const std::vector<ParticleMotion>&, std::vector<LinkLoad>&);
template StepResult collide_stream(Grid<double>&, const UpdateOptions&, const Coverage&,
                                   const std::vector<ParticleMotion>&, std::vector<LinkLoad>&);

void allow_vector_rows(bool allow) {
  vector_rows.store(allow, std::memory_order_relaxed);
}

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
