#include "body.hpp"

#include <numbers>

#include "shapes/mass_properties.hpp"

namespace porefrac::dem {

void Bodies::add_sphere(int identifier, double r, double density, const Vec3& pos, const Vec3& vel,
                        const Vec3& w) {
  const double vol = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double m = density * vol;
  id.push_back(identifier);
  shape.push_back(-1);
  radius.push_back(r);
  bound.push_back(r);
  volume.push_back(vol);
  mass.push_back(m);
  inertia.push_back(Vec3::Constant(0.4 * m * r * r));
  fixed.push_back(0);
  x.push_back(pos);
  v.push_back(vel);
  omega.push_back(w);
  q.push_back(Quat::Identity());
}

void Bodies::add_spheropolyhedron(int identifier, const Polyhedron& core, double r, double density,
                                  const Vec3& vel, const Vec3& w) {
  const MassProperties p = spheropolyhedron_properties(core, r, density);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(p.inertia);
  Eigen::Matrix3d axes = eig.eigenvectors();  // columns: principal axes in world
  if (axes.determinant() < 0.0) axes.col(2) = -axes.col(2);
  Polyhedron body = core;
  for (auto& vtx : body.vertices) vtx = axes.transpose() * (vtx - p.centre);
  body.finish();
  id.push_back(identifier);
  shape.push_back(static_cast<int>(shapes.size()));
  shapes.push_back(body);
  radius.push_back(r);
  bound.push_back(body.bounding_radius() + r);
  volume.push_back(p.volume);
  mass.push_back(p.mass);
  inertia.push_back(eig.eigenvalues());
  fixed.push_back(0);
  x.push_back(p.centre);
  v.push_back(vel);
  omega.push_back(w);
  q.push_back(Quat(axes).normalized());
}

double Bodies::inertia_about_z(std::size_t i) const {
  const Eigen::Matrix3d r = q[i].toRotationMatrix();
  double izz = 0.0;
  for (int k = 0; k < 3; ++k) izz += inertia[i][k] * r(2, k) * r(2, k);
  return izz;
}

Vec3 Bodies::angular_momentum(std::size_t i) const {
  const Eigen::Matrix3d rot = q[i].toRotationMatrix();
  return rot * inertia[i].cwiseProduct(rot.transpose() * omega[i]);
}

}  // namespace porefrac::dem
