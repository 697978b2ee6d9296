#pragma once
// Pressure and velocity at the scene's named points, as time series in DIR/probes.h5:
// time (T), pressure (T x K, Pa, gauge), velocity (T x K x 3, m/s), plus position (K x 3, m)
// and names (K).
#include <memory>
#include <string>
#include <vector>

#include "lbm_model.hpp"
#include "run/h5_series.hpp"

namespace porefrac::lbm {

class ProbeWriter {
 public:
  ProbeWriter(const std::string& dir, const std::vector<ProbeSpec>& probes,
              const scene::LatticeUnits& units);
  // Appends the probes' state at `time`; returns the largest |rho - 1| among them (lattice
  // density less the initial one) and names its probe in `where`.
  double write(double time, const FluidModel& model, std::string* where = nullptr);
  void save(io::StateWriter& out) const {
    if (h5_) h5_->save(out);
  }
  void load(io::StateReader& in) {
    if (h5_) h5_->restore(in);
  }

 private:
  std::vector<ProbeSpec> probes_;
  scene::LatticeUnits units_;
  std::unique_ptr<io::H5Series> h5_;
};

}  // namespace porefrac::lbm
