#pragma once
// Rigid bodies stored as arrays (one entry per particle, mesa_pd style); physics lives in
// effects/. A body is a sphere (shape -1) or a spheropolyhedron: a convex core stored in the
// body's principal frame, dilated by radius R.
#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

#include "shapes/polyhedron.hpp"

namespace porefrac::dem {

using Quat = Eigen::Quaterniond;

// Fixed degrees of freedom: a fixed one keeps its initial velocity (0 unless given).
enum FixedDof : std::uint8_t {
  kFixX = 1,
  kFixY = 2,
  kFixZ = 4,
  kFixRotation = 8,
  kFixAll = 15,
  kFixTilt = 16,  // no rotation about x or y: with kFixZ, in-plane (pseudo-2D) motion
};

struct Bodies {
  std::vector<int> id;
  std::vector<int> shape;      // index into shapes, -1 for a sphere
  std::vector<double> radius;  // sphere radius, or dilation radius R
  std::vector<double> bound;   // bounding sphere radius about the centre of mass
  std::vector<double> mass;
  std::vector<double> volume;
  std::vector<Vec3> inertia;        // principal moments (body frame = principal frame)
  std::vector<std::uint8_t> fixed;  // FixedDof mask
  std::vector<Vec3> x, v, omega;    // centre of mass, velocity, angular velocity (world)
  std::vector<Quat> q;              // body to world
  std::vector<Polyhedron> shapes;   // cores in the body frame, relative to the centre of mass

  std::size_t size() const { return id.size(); }
  void add_sphere(int identifier, double r, double density, const Vec3& pos, const Vec3& vel,
                  const Vec3& w);
  // core: vertices in world coordinates (finished). Its centre of mass and principal axes
  // define the body frame; the initial orientation maps them back onto the given placement.
  void add_spheropolyhedron(int identifier, const Polyhedron& core, double r, double density,
                            const Vec3& vel, const Vec3& w);
  bool is_sphere(std::size_t i) const { return shape[i] < 0; }
  // Mass for contact laws: infinite (0 inverse) for a particle fixed in translation.
  double inverse_mass(std::size_t i) const {
    return (fixed[i] & (kFixX | kFixY | kFixZ)) == (kFixX | kFixY | kFixZ) ? 0.0 : 1.0 / mass[i];
  }
  // Angular momentum (world) of body i.
  Vec3 angular_momentum(std::size_t i) const;
  // Moment of inertia of body i about the world's z axis through its centre (what an in-plane
  // body spins with).
  double inertia_about_z(std::size_t i) const;
};

// Accumulated loads for one substep.
struct Loads {
  std::vector<Vec3> force, torque;
  void reset(std::size_t n) {
    force.assign(n, Vec3::Zero());
    torque.assign(n, Vec3::Zero());
  }
};

}  // namespace porefrac::dem
