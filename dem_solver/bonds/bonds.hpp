#pragma once
// Cohesive bonds between antiparallel faces of neighbouring spheropolyhedra (seed eq. 9-10),
// stored as arrays. Each bond end is a material point fixed in its particle: the centre of
// the shared face area projected on that particle's face; L0 is the initial gap.
#include <array>
#include <vector>

#include "body.hpp"

namespace porefrac::dem {

struct BreakEvent {
  int bond, a, b;
  double time;    // s
  Vec3 position;  // middle of the two bond ends, m
  double eps_n, eps_t;
  bool shear;  // eps_t > eps_n
};

// Part of a bond's flow channel: a convex quad in the x-y plane (counter-clockwise, world, m)
// extruded over [z_low, z_high].
struct ChannelPiece {
  int bond;  // index into Bonds
  std::array<Vec2, 4> xy;
  double z_low, z_high;
};

struct Bonds {
  std::vector<int> id, a, b, face_a, face_b;
  std::vector<double> area, gap, threshold;
  std::vector<Vec3> end_a, end_b;        // body frames of a and b
  std::vector<Vec3> normal_a, normal_b;  // outward face normals, body frames
  std::vector<Vec3> centre0, normal0;    // world, t = 0 (published)
  std::vector<char> intact;
  std::vector<BreakEvent> events;    // breaks not yet published
  std::vector<ChannelPiece> pieces;  // flow-channel geometry, where the scene provides it
  std::size_t size() const { return id.size(); }
};

// Kinematics of one bond: current ends, normal and strains.
struct BondState {
  Vec3 end_a, end_b;  // world
  Vec3 n, t;          // unit normal (a to b) and tangential direction of the offset
  double eps_n;       // opening over L0, >= 0 (compression is left to contact)
  double eps_t;       // tangential offset over L0, >= 0
};

BondState bond_state(const Bodies& bodies, const Bonds& bonds, std::size_t k);

// Bonds every pair of antiparallel faces (spheropolyhedra only) whose planes are at most
// max_gap apart (max_gap < 0: R_a + R_b, the gap at which the dilated surfaces touch) and whose
// projections share area. Thresholds are left at zero.
Bonds find_bonds(const Bodies& bodies, double max_gap);

}  // namespace porefrac::dem
