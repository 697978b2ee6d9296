#pragma once
// particles.h5 (time, position, velocity, omega, orientation, hydro_force, hydro_torque; SI,
// time axis first) and its particles.xdmf companion.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "body.hpp"
#include "effects/effect.hpp"
#include "run/h5_series.hpp"

namespace porefrac::dem {

class ParticleWriter {
 public:
  ParticleWriter(const std::string& dir, std::size_t n_particles);
  // hydro: the hydrodynamic force and torque (about the centre of mass) applied over the step
  // that ended at time t.
  void write(double t, const Bodies& b, const HydroLoads& hydro);
  // Brings particles.xdmf up to date (also done at most every few seconds while writing).
  void write_xdmf();
  // Checkpoint: the rows of particles.h5 so far; load writes them again into the new file.
  void save(io::StateWriter& out) const {
    h5_.save(out);
    out.put(times_);
  }
  void load(io::StateReader& in) {
    h5_.restore(in);
    in.get(times_);
    xdmf_rows_ = 0;
  }
  // Brings particles.xdmf up to date; a failure is reported, not thrown (a destructor).
  ~ParticleWriter();

 private:
  std::string dir_;
  std::size_t n_;
  io::H5Series h5_;
  std::vector<double> times_;
  std::size_t xdmf_rows_ = 0;
  double last_xdmf_ = -1e300;
};

}  // namespace porefrac::dem
