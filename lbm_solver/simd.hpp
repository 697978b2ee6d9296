#pragma once
// W lanes of T as one value (GCC vector extensions), so that the scalar expressions of the
// lattice and the collision operators (lattice.hpp, collision/) run unchanged on W cells at a
// time: the same operations in the same order per lane, hence the same bits as the scalar
// code. Constructing from a number converts it to T first (as T(x) does for a scalar), then
// broadcasts. Used only inside functions compiled for a vector ISA (collide_stream.cpp), into
// which everything here must be inlined: a Simd passed across a call between code compiled for
// different instruction sets would not arrive intact.
#include <immintrin.h>

#include <cstring>
#include <type_traits>

// Simd values only live inside those functions (all inlined), never across a call boundary.
#pragma GCC diagnostic ignored "-Wpsabi"

namespace porefrac::lbm {

template <class T, int W>
struct Simd {
  typedef T V __attribute__((vector_size(W * sizeof(T))));
  using Lane = std::conditional_t<sizeof(T) == 8, long long, int>;
  typedef Lane M __attribute__((vector_size(W * sizeof(T))));  // lane masks: 0 or -1
  static constexpr int kWidth = W;
  V v;

  Simd() = default;
  Simd(T s) : v(V{} + s) {}
  template <class S>
  requires(!__is_same(S, T)) explicit Simd(S s) : v(V{} + static_cast<T>(s)) {}
  static Simd of(V x) {
    Simd r;
    r.v = x;
    return r;
  }

  static Simd load(const T* p) {
    Simd r;
    std::memcpy(&r.v, p, sizeof(V));
    return r;
  }
  void store(T* p) const { std::memcpy(p, &v, sizeof(V)); }

  friend Simd operator+(Simd a, Simd b) { return of(a.v + b.v); }
  friend Simd operator-(Simd a, Simd b) { return of(a.v - b.v); }
  friend Simd operator*(Simd a, Simd b) { return of(a.v * b.v); }
  friend Simd operator/(Simd a, Simd b) { return of(a.v / b.v); }
  friend Simd operator-(Simd a) { return of(-a.v); }
  Simd& operator+=(Simd b) {
    v += b.v;
    return *this;
  }
  Simd& operator-=(Simd b) {
    v -= b.v;
    return *this;
  }
  Simd& operator*=(Simd b) {
    v *= b.v;
    return *this;
  }
};

// Per lane: lane l of a where take[l], of b elsewhere.
template <class T, int W>
inline Simd<T, W> select(const bool (&take)[W], Simd<T, W> a, Simd<T, W> b) {
  typename Simd<T, W>::M m;
  for (int l = 0; l < W; ++l) m[l] = take[l] ? -1 : 0;
  return Simd<T, W>::of(m ? a.v : b.v);
}

// Stores v at p (on a vector boundary) bypassing the caches: no read for ownership.
[[gnu::target("avx512f")]] inline void stream(double* p, Simd<double, 8> v) {
  _mm512_stream_pd(p, reinterpret_cast<__m512d>(v.v));
}
[[gnu::target("avx512f")]] inline void stream(float* p, Simd<float, 16> v) {
  _mm512_stream_ps(p, reinterpret_cast<__m512>(v.v));
}
[[gnu::target("avx")]] inline void stream(double* p, Simd<double, 4> v) {
  _mm256_stream_pd(p, reinterpret_cast<__m256d>(v.v));
}
[[gnu::target("avx")]] inline void stream(float* p, Simd<float, 8> v) {
  _mm256_stream_ps(p, reinterpret_cast<__m256>(v.v));
}

// Bit l set where lo < a_l < hi and b_l < bmax (ordered: false for NaN), as the scalar
// comparisons give.
[[gnu::target("avx512f")]] inline unsigned in_range(Simd<double, 8> a, double lo, double hi,
                                                    Simd<double, 8> b, double bmax) {
  const __m512d x = reinterpret_cast<__m512d>(a.v), y = reinterpret_cast<__m512d>(b.v);
  return _mm512_cmp_pd_mask(x, _mm512_set1_pd(lo), _CMP_GT_OQ) &
         _mm512_cmp_pd_mask(x, _mm512_set1_pd(hi), _CMP_LT_OQ) &
         _mm512_cmp_pd_mask(y, _mm512_set1_pd(bmax), _CMP_LT_OQ);
}
[[gnu::target("avx512f")]] inline unsigned in_range(Simd<float, 16> a, float lo, float hi,
                                                    Simd<float, 16> b, float bmax) {
  const __m512 x = reinterpret_cast<__m512>(a.v), y = reinterpret_cast<__m512>(b.v);
  return _mm512_cmp_ps_mask(x, _mm512_set1_ps(lo), _CMP_GT_OQ) &
         _mm512_cmp_ps_mask(x, _mm512_set1_ps(hi), _CMP_LT_OQ) &
         _mm512_cmp_ps_mask(y, _mm512_set1_ps(bmax), _CMP_LT_OQ);
}
[[gnu::target("avx")]] inline unsigned in_range(Simd<double, 4> a, double lo, double hi,
                                                Simd<double, 4> b, double bmax) {
  const __m256d x = reinterpret_cast<__m256d>(a.v), y = reinterpret_cast<__m256d>(b.v);
  return _mm256_movemask_pd(
      _mm256_and_pd(_mm256_and_pd(_mm256_cmp_pd(x, _mm256_set1_pd(lo), _CMP_GT_OQ),
                                  _mm256_cmp_pd(x, _mm256_set1_pd(hi), _CMP_LT_OQ)),
                    _mm256_cmp_pd(y, _mm256_set1_pd(bmax), _CMP_LT_OQ)));
}
[[gnu::target("avx")]] inline unsigned in_range(Simd<float, 8> a, float lo, float hi,
                                                Simd<float, 8> b, float bmax) {
  const __m256 x = reinterpret_cast<__m256>(a.v), y = reinterpret_cast<__m256>(b.v);
  return _mm256_movemask_ps(
      _mm256_and_ps(_mm256_and_ps(_mm256_cmp_ps(x, _mm256_set1_ps(lo), _CMP_GT_OQ),
                                  _mm256_cmp_ps(x, _mm256_set1_ps(hi), _CMP_LT_OQ)),
                    _mm256_cmp_ps(y, _mm256_set1_ps(bmax), _CMP_LT_OQ)));
}

}  // namespace porefrac::lbm
