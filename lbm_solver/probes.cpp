#include "probes.hpp"

#include <cmath>

namespace porefrac::lbm {

ProbeWriter::ProbeWriter(const std::string& dir, const std::vector<ProbeSpec>& probes,
                         const scene::LatticeUnits& units)
    : probes_(probes), units_(units) {
  if (probes_.empty()) return;
  h5_ = std::make_unique<io::H5Series>(dir + "/probes.h5");
  const hsize_t k = probes_.size();
  h5_->add("time", {});
  h5_->add("pressure", {k});
  h5_->add("velocity", {k, 3});
  std::vector<double> pos;
  std::vector<std::string> names;
  for (const auto& p : probes_) {
    pos.insert(pos.end(), p.position.begin(), p.position.end());
    names.push_back(p.name);
  }
  h5_->write_array("position", {k, 3}, pos.data());
  h5_->write_strings("names", names);
}

double ProbeWriter::write(double time, const FluidModel& model, std::string* where) {
  if (!h5_) return 0.0;
  std::vector<double> pressure, velocity;
  double largest = 0.0;
  for (const auto& p : probes_) {
    const double x[3] = {units_.length(p.position[0]), units_.length(p.position[1]),
                         units_.length(p.position[2])};
    double rho, u[3];
    model.sample(x, rho, u);
    if (std::abs(rho - 1.0) > largest) {
      largest = std::abs(rho - 1.0);
      if (where) *where = p.name;
    }
    pressure.push_back(units_.to_si_pressure(probe_gauge_pressure(rho)));
    for (double c : u) velocity.push_back(units_.to_si_velocity(c));
  }
  h5_->append("time", &time);
  h5_->append("pressure", pressure.data());
  h5_->append("velocity", velocity.data());
  h5_->flush();
  return largest;
}

}  // namespace porefrac::lbm
