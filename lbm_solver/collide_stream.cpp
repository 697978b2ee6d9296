#include "collide_stream.hpp"

#include <algorithm>
#include <atomic>
#include <type_traits>
#include <variant>

#include "psm_vector.hpp"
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

// What the rows that hold partially saturated cells need besides the lattice. The solid operator
// is a type parameter, so that a row's kernel holds only the scene's.
template <SolidOperator SolidOp>
struct Solids {
  static constexpr SolidOperator kOperator = SolidOp;
  const Coverage& cov;
  const std::vector<ParticleMotion>& p;
  std::vector<LinkLoad>& loads;
  double tau;
  SolidWeight weight;
  bool asleep(std::size_t c) const { return !cov.asleep.empty() && cov.asleep[c]; }
  // The collision of one covered cell (cov.slot[c] >= 0) from its fluid update.
  template <class T>
  PF_INLINE void collide(std::size_t c, int i, int j, int k, const T* fi, const T* delta, T rho,
                         const T* u, T* out) const {
    const std::int32_t s = cov.slot[c];
    const double centre[3] = {i + 0.5, j + 0.5, k + 0.5};
    const std::uint32_t b = cov.begin[s];
    psm_cell<SolidOp>(fi, delta, rho, u, weight, &cov.links[b], &cov.load_of[b],
                      cov.begin[s + 1] - b, p, centre, loads.data(), out);
  }
};

// Cells x0 <= x < x1 of a row that holds partially saturated cells: cell by cell.
template <class T, class Op, bool Forced, class Solids>
bool mixed_cells(Grid<T>& g, int j, int k, int x0, int x1, const Kernel<T, Op>& r,
                 const Solids& solids) {
  bool ok = true;
  std::size_t c = g.index(x0, j, k);
  for (int i = x0; i < x1; ++i, ++c) {
    if (solids.asleep(c)) continue;
    T fi[kQ], delta[kQ], rho, m[3], u[3];
    PF_UNROLL for (int q = 0; q < kQ; ++q) fi[q] = g.f[q * g.cells + c - g.offset[q]];
    moments(fi, rho, m);
    fluid_velocity<T, Forced>(rho, m, r.accel, u);
    ok = ok && in_band(rho, u);
    Op::template delta<T, Forced>(fi, rho, u, r.accel, r.rates, delta);
    T out[kQ];
    if (solids.cov.slot[c] < 0) {
      PF_UNROLL for (int q = 0; q < kQ; ++q) out[q] = fi[q] + delta[q];
    } else {
      solids.collide(c, i, j, k, fi, delta, rho, u, out);
    }
    PF_UNROLL for (int q = 0; q < kQ; ++q) g.next[q * g.cells + c] = out[q];
  }
  return ok;
}

// fluid_cells on V::kWidth cells at a time: the same expressions on vectors, so the same bits.
// Rows start on a cache line (see Grid), so every whole vector is stored bypassing the caches
// (no read for ownership of next: 240 B per double update instead of 360). A vector that
// holds partially saturated cells runs the solid collision on all its lanes (psm_vector) in
// double precision; in single precision it is stored normally and its covered cells are
// redone one by one from its lanes (with AVX2 its line's other half may be streamed: slower,
// same result). The last nx mod W cells go cell by cell, into a cache line no streamed store
// touches (a line written both ways is flushed and re-read, which costs more than the
// streaming saves).
template <class V, class T, class Op, bool Forced, bool HasSolid, class Solids>
[[gnu::always_inline]] inline bool simd_row(Grid<T>& g, int j, int k, const Op& op,
                                            const Kernel<T, Op>& r, const Solids& solids) {
  constexpr int W = V::kWidth;
  // Each of the 15 source streams is fetched 4 cache lines ahead: the collision's arithmetic
  // fills the reorder window, which then holds too few loads to keep the memory busy
  // (about 10 % faster in double than leaving it to the hardware prefetcher alone).
  constexpr int kAhead = 256 / sizeof(T);
  const std::size_t c0 = g.index(0, j, k);
  const typename Op::template Rates<V> rates = op.template rates<V>(solids.tau);
  const V accel[3] = {V(r.accel[0]), V(r.accel[1]), V(r.accel[2])};
  const T* src[kQ];
  T* dst[kQ];
  PF_UNROLL for (int q = 0; q < kQ; ++q) {
    src[q] = g.f.data() + q * g.cells + c0 - g.offset[q];
    dst[q] = g.next.data() + q * g.cells + c0;
  }
  constexpr unsigned kAll = (1u << W) - 1;
  unsigned ok = kAll;
  // Vectors past the row's last whole cache line (with AVX2 a line holds two) share it with
  // the cell-by-cell tail, so they are stored normally.
  const int whole = g.nx / W * W, streamed = g.nx / Grid<T>::kLead * Grid<T>::kLead;
  for (int x = 0; x < whole; x += W) {
    // Cells inside static solids that sleep (dormant.hpp) do so by whole cache lines: their
    // vectors are skipped (their sources still fetched ahead, for the vectors after them).
    if (HasSolid && solids.asleep(c0 + x)) {
      PF_UNROLL for (int q = 0; q < kQ; ++q) __builtin_prefetch(src[q] + x + kAhead);
      continue;
    }
    const bool nt = x < streamed;
    auto put = [&](int q, V v) __attribute__((always_inline)) {
      if (nt)
        stream(dst[q] + x, v);
      else
        v.store(dst[q] + x);
    };
    V fi[kQ], delta[kQ], rho, m[3], u[3];
    PF_UNROLL for (int q = 0; q < kQ; ++q) fi[q] = V::load(src[q] + x);
    PF_UNROLL for (int q = 0; q < kQ; ++q) __builtin_prefetch(src[q] + x + kAhead);
    moments(fi, rho, m);
    fluid_velocity<V, Forced>(rho, m, accel, u);
    const V uu = dot(u, u);
    ok &= in_range(rho, T(kMinDensity), T(kMaxDensity), uu, T(kMaxSpeed * kMaxSpeed));
    Op::template delta<V, Forced>(fi, rho, u, accel, rates, delta);
    bool covered = false;
    if constexpr (HasSolid)
      for (int l = 0; l < W; ++l) covered |= solids.cov.slot[c0 + x + l] >= 0;
    if (!covered) {
      PF_UNROLL for (int q = 0; q < kQ; ++q) put(q, fi[q] + delta[q]);
      continue;
    }
    if constexpr (std::is_same_v<T, double>) {
      V out[kQ];
      psm_vector<Solids::kOperator, W>(fi, delta, rho, u, c0 + x, x, j, k, solids.cov, solids.p,
                                       solids.weight, solids.loads.data(), out);
      PF_UNROLL for (int q = 0; q < kQ; ++q) put(q, out[q]);
      continue;
    }
    PF_UNROLL for (int q = 0; q < kQ; ++q)(fi[q] + delta[q]).store(dst[q] + x);
    T fi_s[kQ][W], delta_s[kQ][W], rho_s[W], u_s[3][W];
    PF_UNROLL for (int q = 0; q < kQ; ++q) {
      fi[q].store(fi_s[q]);
      delta[q].store(delta_s[q]);
    }
    rho.store(rho_s);
    if constexpr (Solids::kOperator != SolidOperator::kBounceBackNonEquilibrium)
      for (int a = 0; a < 3; ++a) u[a].store(u_s[a]);
    for (int l = 0; l < W; ++l) {
      const std::size_t c = c0 + x + l;
      if (solids.cov.slot[c] < 0) continue;
      T fl[kQ], dl[kQ], out[kQ];
      PF_UNROLL for (int q = 0; q < kQ; ++q) {
        fl[q] = fi_s[q][l];
        dl[q] = delta_s[q][l];
      }
      T ul[3] = {};
      if constexpr (Solids::kOperator != SolidOperator::kBounceBackNonEquilibrium)
        for (int a = 0; a < 3; ++a) ul[a] = u_s[a][l];
      solids.collide(c, x + l, j, k, fl, dl, rho_s[l], ul, out);
      PF_UNROLL for (int q = 0; q < kQ; ++q) dst[q][x + l] = out[q];
    }
  }
  __builtin_ia32_sfence();  // the streamed stores are visible before the step ends
  const bool tail_ok = HasSolid ? mixed_cells<T, Op, Forced>(g, j, k, whole, g.nx, r, solids)
                                : fluid_cells<T, Op, Forced>(g, c0, whole, g.nx, r);
  return ok == kAll && tail_ok;
}

// The vector rows, one per instruction set; chosen at run time (see row_kind).
template <class T, class Op, bool Forced, bool HasSolid, class Solids>
[[gnu::target("avx512f,avx512dq"), gnu::flatten]] bool row_avx512(Grid<T>& g, int j, int k,
                                                                  const Op& op,
                                                                  const Kernel<T, Op>& r,
                                                                  const Solids& solids) {
  return simd_row<Simd<T, 64 / sizeof(T)>, T, Op, Forced, HasSolid>(g, j, k, op, r, solids);
}
template <class T, class Op, bool Forced, bool HasSolid, class Solids>
[[gnu::target("avx2"), gnu::flatten]] bool row_avx2(Grid<T>& g, int j, int k, const Op& op,
                                                    const Kernel<T, Op>& r, const Solids& solids) {
  return simd_row<Simd<T, 32 / sizeof(T)>, T, Op, Forced, HasSolid>(g, j, k, op, r, solids);
}

// One row with the kernels of instruction set `kind`.
template <class T, class Op, bool Forced, bool HasSolid, class Solids>
bool row(int kind, Grid<T>& g, int j, int k, const Op& op, const Kernel<T, Op>& r,
         const Solids& solids) {
  if (kind == 2) return row_avx512<T, Op, Forced, HasSolid>(g, j, k, op, r, solids);
  if (kind == 1) return row_avx2<T, Op, Forced, HasSolid>(g, j, k, op, r, solids);
  if constexpr (HasSolid)
    return mixed_cells<T, Op, Forced>(g, j, k, 0, g.nx, r, solids);
  else
    return fluid_cells<T, Op, Forced>(g, g.index(0, j, k), 0, g.nx, r);
}

// 2: AVX-512 (F and DQ), 1: AVX2 (neither enables FMA, which would change the rounding), 0: the
// compiler's vectorisation of fluid_cells; at most the limit set by limit_vector_rows.
std::atomic<int> vector_limit{2};

int row_kind() {
  static const int isa = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq") ? 2
                         : __builtin_cpu_supports("avx2")                                        ? 1
                                                          : 0;
  return std::min(isa, vector_limit.load(std::memory_order_relaxed));
}

template <class T, class Op, bool Forced, class Solids>
bool update(Grid<T>& g, const Kernel<T, Op>& r, const Op& op, const Solids& solids) {
  bool healthy = true;
  const bool any_solid = !solids.cov.links.empty();
  const int kind = row_kind();
#pragma omp parallel for collapse(2) schedule(static) reduction(&& : healthy)
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j) {
      const bool ok = any_solid && solids.cov.row_has_solid[j + g.ny * k]
                          ? row<T, Op, Forced, true>(kind, g, j, k, op, r, solids)
                          : row<T, Op, Forced, false>(kind, g, j, k, op, r, solids);
      healthy = healthy && ok;
    }
  g.swap();
  return healthy;
}

}  // namespace

template <class T>
StepResult collide_stream(Grid<T>& g, const UpdateOptions& opt, const Coverage& cov,
                          const std::vector<ParticleMotion>& p, std::vector<LinkLoad>& loads) {
  loads.resize(cov.load_begin.empty() ? 0 : cov.load_begin.back());
  const bool forced = opt.accel[0] != 0.0 || opt.accel[1] != 0.0 || opt.accel[2] != 0.0;
  // One instantiation of the kernels per operator of the registry (and with or without force).
  const bool ok = std::visit(
      [&]<class Op>(const Op& op) {
        const Kernel<T, Op> r{op.template rates<T>(opt.tau),
                              {static_cast<T>(opt.accel[0]), static_cast<T>(opt.accel[1]),
                               static_cast<T>(opt.accel[2])}};
        auto run = [&]<SolidOperator S>() {
          const Solids<S> solids{cov, p, loads, opt.tau, opt.solid_weight()};
          return forced ? update<T, Op, true>(g, r, op, solids)
                        : update<T, Op, false>(g, r, op, solids);
        };
        switch (opt.solid_operator) {
          case SolidOperator::kNobleTorczynski:
            return run.template operator()<SolidOperator::kNobleTorczynski>();
          case SolidOperator::kSuperposition:
            return run.template operator()<SolidOperator::kSuperposition>();
          default:
            return run.template operator()<SolidOperator::kBounceBackNonEquilibrium>();
        }
      },
      opt.collision);
  return StepResult{ok};
}

template StepResult collide_stream(Grid<float>&, const UpdateOptions&, const Coverage&,
                                   const std::vector<ParticleMotion>&, std::vector<LinkLoad>&);
template StepResult collide_stream(Grid<double>&, const UpdateOptions&, const Coverage&,
                                   const std::vector<ParticleMotion>&, std::vector<LinkLoad>&);

void limit_vector_rows(VectorRows limit) {
  vector_limit.store(static_cast<int>(limit), std::memory_order_relaxed);
}

void sum_loads(const Coverage& cov, const std::vector<LinkLoad>& loads, std::size_t n_particles,
               std::vector<LinkLoad>& per_particle) {
  per_particle.assign(n_particles, LinkLoad{{0, 0, 0}, {0, 0, 0}});
  const long n = static_cast<long>(
      std::min(n_particles, cov.load_begin.empty() ? 0 : cov.load_begin.size() - 1));
  // A particle's loads lie in cell order (Coverage::load_of): each sum runs in cell order,
  // whichever thread does it.
#pragma omp parallel for schedule(dynamic, 16) if (n > 16)
  for (long p = 0; p < n; ++p) {
    LinkLoad& t = per_particle[p];
    for (std::uint32_t l = cov.load_begin[p]; l < cov.load_begin[p + 1]; ++l)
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
