#pragma once
// Pressure (density) inlet or outlet, held at the ghost-cell centres half a cell outside the
// face, by non-equilibrium extrapolation. Scene name "pressure"; key pressure, gauge Pa.
#include <array>

#include "boundary/condition.hpp"
#include "run/units.hpp"

namespace porefrac::lbm {

struct Pressure {
  static constexpr const char* kName = "pressure";
  static constexpr std::array<const char*, 1> kKeys{"pressure"};
  static constexpr bool kPaired = false;
  static constexpr int kRank = 2;

  double density = 1.0;  // lattice units

  template <class Reader>
  static Pressure read(const Reader& t, const scene::LatticeUnits& u) {
    return {density_at_pressure(u.pressure(t.number(kKeys[0])))};
  }
  static void cross(int axis, LinkGeometry& l) { cross_face(axis, l); }
  // A pressure ramp scales the gauge pressure: the density's excess over 1.
  static double ramped(double density, double ramp) { return 1.0 + ramp * (density - 1.0); }
  // Reads the ghost's neighbour across the face, not the link's target.
  template <class T>
  GhostLink link(const Grid<T>& g, const LinkGeometry& l) const {
    const std::size_t cell = g.index(l.normal[0], l.normal[1], l.normal[2]);
    return {l.dst(g), l.q * g.cells + cell, cell, l.q, density};
  }
  // The density and velocity of the interior cell the last link read (Boundaries::apply).
  struct Cache {
    std::size_t cell = ~std::size_t{0};
    double rho = 0.0, u[3] = {0.0, 0.0, 0.0};
  };
  // Guo, Zheng & Shi (2002): the equilibrium of the imposed density and the neighbour's
  // velocity, plus the neighbour's non-equilibrium part, so shear stress passes intact.
  template <class T>
  static void apply(Grid<T>& g, const GhostLink& l, Cache& c) {
    if (c.cell != l.cell) {
      double fi[kQ], m[3];
      for (int q = 0; q < kQ; ++q) fi[q] = g.at(q, l.cell);
      moments(fi, c.rho, m);
      for (int a = 0; a < 3; ++a) c.u[a] = m[a] / c.rho;
      c.cell = l.cell;
    }
    const double* u = c.u;
    g.f[l.dst] = static_cast<T>(equilibrium(l.q, l.value, u[0], u[1], u[2]) +
                                (g.f[l.src] - equilibrium(l.q, c.rho, u[0], u[1], u[2])));
  }
};

}  // namespace porefrac::lbm
