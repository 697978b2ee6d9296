#pragma once
// Velocity inlet or outlet at the face: moving-wall bounce-back (Ladd). Scene name
// "velocity"; key velocity = [ux, uy, uz], m/s.
#include <array>

#include "boundary/condition.hpp"
#include "run/units.hpp"

namespace porefrac::lbm {

struct Velocity {
  static constexpr const char* kName = "velocity";
  static constexpr std::array<const char*, 1> kKeys{"velocity"};
  static constexpr bool kPaired = false;
  static constexpr int kRank = 3;

  double velocity[3] = {0.0, 0.0, 0.0};  // lattice units

  template <class Reader>
  static Velocity read(const Reader& t, const scene::LatticeUnits& u) {
    const auto v = t.vec3(kKeys[0]);
    return {{u.velocity(v[0]), u.velocity(v[1]), u.velocity(v[2])}};
  }
  static void cross(int axis, LinkGeometry& l) { cross_face(axis, l); }
  template <class T>
  GhostLink link(const Grid<T>& g, const LinkGeometry& l) const {
    const std::size_t cell = l.target(g);
    const double eu =
        kE[l.q][0] * velocity[0] + kE[l.q][1] * velocity[1] + kE[l.q][2] * velocity[2];
    return {l.dst(g), kOpp[l.q] * g.cells + cell, cell, l.q, 6.0 * kW[l.q] * eu};
  }
  // f = f_opp + 6 w rho e.u_b, rho of the interior cell.
  template <class T>
  static void apply(Grid<T>& g, const GhostLink& l) {
    double fi[kQ];
    for (int q = 0; q < kQ; ++q) fi[q] = g.at(q, l.cell);
    g.f[l.dst] = static_cast<T>(g.f[l.src] + density(fi) * l.value);
  }
};

}  // namespace porefrac::lbm
