#include "integrator.hpp"

#include <algorithm>

#include "parallel.hpp"

namespace porefrac::dem {
namespace {

// Rotation of the body frame by angle*axis (body axes), as a quaternion.
Quat turn(const Vec3& axis_angle) {
  const double angle = axis_angle.norm();
  if (angle == 0.0) return Quat::Identity();
  return Quat(Eigen::AngleAxisd(angle, axis_angle / angle));
}

// Torque-free rotation for dt with world angular momentum L (DLM splitting).
void free_rotation(Quat& q, const Vec3& inertia, const Vec3& L, double dt) {
  Vec3 lb = q.conjugate() * L;  // body-frame angular momentum
  auto sub = [&](int k, double h) {
    const double theta = lb[k] / inertia[k] * h;
    Vec3 axis = Vec3::Zero();
    axis[k] = theta;
    const Quat t = turn(axis);
    q = q * t;
    // turn(-axis) is the conjugate, bit for bit (the identity stays the identity).
    lb = (t.vec().isZero(0.0) ? t : t.conjugate()) * lb;
  };
  sub(0, 0.5 * dt);
  sub(1, 0.5 * dt);
  sub(2, dt);
  sub(1, 0.5 * dt);
  sub(0, 0.5 * dt);
  q.normalize();
}

}  // namespace

void integrate(Bodies& b, const Loads& loads, double dt) {
  const long n = static_cast<long>(b.size());
  const long cores = std::count_if(b.shape.begin(), b.shape.end(), [](int s) { return s >= 0; });
  const double work = kIntegrateSphereNs * static_cast<double>(n - cores) +
                      kIntegrateCoreNs * static_cast<double>(cores);
#pragma omp parallel for schedule(static) if (worth_parallel(work))
  for (long i = 0; i < n; ++i) {
    const std::uint8_t fix = b.fixed[i];
    for (int a = 0; a < 3; ++a)
      if (!(fix & (1u << a))) b.v[i][a] += loads.force[i][a] / b.mass[i] * dt;
    b.x[i] += b.v[i] * dt;
    const Vec3& inertia = b.inertia[i];
    const bool isotropic = inertia.x() == inertia.y() && inertia.y() == inertia.z();
    if ((fix & kFixTilt) && !(fix & kFixRotation)) {  // spins about z only
      const double izz = b.inertia_about_z(i);
      b.omega[i] = Vec3(0.0, 0.0, b.omega[i].z() + loads.torque[i].z() / izz * dt);
      b.q[i] = (turn(b.omega[i] * dt) * b.q[i]).normalized();
      continue;
    }
    if (fix & kFixRotation || isotropic) {
      if (!(fix & kFixRotation)) b.omega[i] += loads.torque[i] / inertia.x() * dt;
      b.q[i] = (turn(b.omega[i] * dt) * b.q[i]).normalized();
      continue;
    }
    const Vec3 L = b.angular_momentum(i) + loads.torque[i] * dt;
    free_rotation(b.q[i], inertia, L, dt);
    b.omega[i] = b.q[i] * (b.q[i].conjugate() * L).cwiseQuotient(inertia);
  }
}

}  // namespace porefrac::dem
