#include "cell_area.hpp"

#include <cmath>

namespace porefrac::lbm {
namespace {

constexpr int kMaxCorners = 8 + 4;  // a convex n-gon clipped by 4 half-planes

// Keeps the part of poly (m corners) with s * (coordinate axis - limit) <= 0.
int clip(const double* in, int m, int axis, double limit, double s, double* out) {
  int k = 0;
  for (int a = 0; a < m; ++a) {
    const double* p = in + 2 * a;
    const double* q = in + 2 * ((a + 1) % m);
    const bool ip = s * (p[axis] - limit) <= 0.0, iq = s * (q[axis] - limit) <= 0.0;
    if (ip) {
      out[2 * k] = p[0];
      out[2 * k + 1] = p[1];
      ++k;
    }
    if (ip != iq) {
      const double t = (limit - p[axis]) / (q[axis] - p[axis]);
      out[2 * k] = p[0] + t * (q[0] - p[0]);
      out[2 * k + 1] = p[1] + t * (q[1] - p[1]);
      ++k;
    }
  }
  return k;
}

}  // namespace

double square_fraction(const double* xy, int n, int i, int j) {
  double a[2 * kMaxCorners], b[2 * kMaxCorners];
  int m = clip(xy, n, 0, i, -1.0, a);
  m = clip(a, m, 0, i + 1, 1.0, b);
  m = clip(b, m, 1, j, -1.0, a);
  m = clip(a, m, 1, j + 1, 1.0, b);
  if (m < 3) return 0.0;
  double area = 0.0;
  for (int k = 0; k < m; ++k) {
    const int l = (k + 1) % m;
    area += b[2 * k] * b[2 * l + 1] - b[2 * k + 1] * b[2 * l];
  }
  return std::abs(0.5 * area);
}

}  // namespace porefrac::lbm
