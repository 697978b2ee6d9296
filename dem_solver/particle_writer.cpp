#include "particle_writer.hpp"

#include <iostream>

#include "run/output_names.hpp"
#include "run/xdmf.hpp"

namespace porefrac::dem {

namespace names = io::particles;

ParticleWriter::ParticleWriter(const std::string& dir, std::size_t n)
    : dir_(dir), n_(n), h5_(dir + "/particles.h5") {
  h5_.add(names::kTime, {});
  for (const char* name :
       {names::kPosition, names::kVelocity, names::kOmega, names::kHydroForce, names::kHydroTorque})
    h5_.add(name, {n, 3});
  h5_.add(names::kOrientation, {n, 4});
}

void ParticleWriter::write(double t, const Bodies& b, const HydroLoads& hydro) {
  std::vector<double> row(4 * n_);
  auto put3 = [&](const char* name, const std::vector<Vec3>& v) {
    for (std::size_t i = 0; i < n_; ++i)
      for (int a = 0; a < 3; ++a) row[3 * i + a] = v[i][a];
    h5_.append(name, row.data());
  };
  h5_.append(names::kTime, &t);
  put3(names::kPosition, b.x);
  put3(names::kVelocity, b.v);
  put3(names::kOmega, b.omega);
  put3(names::kHydroForce, hydro.force);
  put3(names::kHydroTorque, hydro.torque);
  for (std::size_t i = 0; i < n_; ++i) {
    row[4 * i] = b.q[i].w();
    row[4 * i + 1] = b.q[i].x();
    row[4 * i + 2] = b.q[i].y();
    row[4 * i + 3] = b.q[i].z();
  }
  h5_.append(names::kOrientation, row.data());
  h5_.flush();
  times_.push_back(t);
  // Rewriting the companion costs O(rows); at most every 2 s keeps long runs linear.
  const double now =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  if (now - last_xdmf_ > 2.0) {
    write_xdmf();
    last_xdmf_ = now;
  }
}

ParticleWriter::~ParticleWriter() {
  try {
    write_xdmf();
  } catch (const std::exception& e) {
    std::cerr << "solid: " << e.what() << "\n";
  }
}

void ParticleWriter::write_xdmf() {
  if (xdmf_rows_ == times_.size()) return;
  io::write_particles_xdmf(dir_ + "/particles.xdmf", "particles.h5", times_, static_cast<int>(n_));
  xdmf_rows_ = times_.size();
}

}  // namespace porefrac::dem
