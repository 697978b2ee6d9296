#include "flow_channels.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace porefrac::lbm {
namespace {

struct P2 {
  double x, y;
};

// Keeps the part of `poly` with s * (coordinate axis) <= s * limit (Sutherland-Hodgman).
std::vector<P2> clip(const std::vector<P2>& poly, int axis, double limit, double s) {
  std::vector<P2> out;
  auto inside = [&](const P2& p) { return s * ((axis == 0 ? p.x : p.y) - limit) <= 0.0; };
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const P2 &p = poly[k], &q = poly[(k + 1) % poly.size()];
    const bool ip = inside(p), iq = inside(q);
    if (ip) out.push_back(p);
    if (ip != iq) {
      const double a = axis == 0 ? p.x : p.y, b = axis == 0 ? q.x : q.y;
      const double t = (limit - a) / (b - a);
      out.push_back({p.x + t * (q.x - p.x), p.y + t * (q.y - p.y)});
    }
  }
  return out;
}

double area(const std::vector<P2>& p) {
  double a = 0.0;
  for (std::size_t k = 0; k < p.size(); ++k) {
    const P2 &u = p[k], &v = p[(k + 1) % p.size()];
    a += u.x * v.y - u.y * v.x;
  }
  return 0.5 * a;
}

}  // namespace

double square_fraction(const double quad[8], int i, int j) {
  std::vector<P2> p{{quad[0], quad[1]}, {quad[2], quad[3]}, {quad[4], quad[5]}, {quad[6], quad[7]}};
  p = clip(p, 0, i, -1.0);
  p = clip(p, 0, i + 1, 1.0);
  p = clip(p, 1, j, -1.0);
  p = clip(p, 1, j + 1, 1.0);
  return p.size() < 3 ? 0.0 : std::abs(area(p));
}

template <class T>
std::vector<Channel> flow_channels(const Grid<T>& g, const porefrac::bonds_t& bonds,
                                   const scene::LatticeUnits& u, double gamma) {
  // Per bond, the cells and the volume fraction its pieces cover (several pieces may share a
  // cell); ordered maps keep the links in cell order whatever the piece order.
  std::vector<std::map<std::size_t, double>> cover(bonds.n);
  for (int p = 0; p < bonds.n_pieces; ++p) {
    const int b = bonds.piece_bond[p];
    if (!bonds.intact[b]) continue;
    double quad[8];
    double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
    for (int c = 0; c < 8; ++c) {
      quad[c] = u.length(bonds.piece_xy[p][c]);
      lo[c % 2] = std::min(lo[c % 2], quad[c]);
      hi[c % 2] = std::max(hi[c % 2], quad[c]);
    }
    const double z0 = u.length(bonds.piece_z[p][0]), z1 = u.length(bonds.piece_z[p][1]);
    const int i0 = std::max(0, static_cast<int>(std::floor(lo[0])));
    const int i1 = std::min(g.nx - 1, static_cast<int>(std::floor(hi[0])));
    const int j0 = std::max(0, static_cast<int>(std::floor(lo[1])));
    const int j1 = std::min(g.ny - 1, static_cast<int>(std::floor(hi[1])));
    const int k0 = std::max(0, static_cast<int>(std::floor(z0)));
    const int k1 = std::min(g.nz - 1, static_cast<int>(std::floor(z1)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) {
        const double a = square_fraction(quad, i, j);
        if (a <= 0.0) continue;
        for (int k = k0; k <= k1; ++k) {
          const double h = std::min<double>(z1, k + 1) - std::max<double>(z0, k);
          if (h > 0.0) cover[b][g.index(i, j, k)] += a * h;
        }
      }
  }
  std::vector<Channel> out;
  for (int b = 0; b < bonds.n; ++b) {
    if (cover[b].empty()) continue;
    Channel ch{bonds.id[b], {}};
    for (const auto& [cell, fraction] : cover[b])
      ch.links.push_back({cell, -1, gamma * std::min(1.0, fraction)});
    out.push_back(std::move(ch));
  }
  return out;
}

template std::vector<Channel> flow_channels(const Grid<float>&, const porefrac::bonds_t&,
                                            const scene::LatticeUnits&, double);
template std::vector<Channel> flow_channels(const Grid<double>&, const porefrac::bonds_t&,
                                            const scene::LatticeUnits&, double);

}  // namespace porefrac::lbm
