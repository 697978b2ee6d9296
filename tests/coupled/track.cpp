#include "track.hpp"

#include <cmath>

#include "run/h5_series.hpp"

namespace porefrac::test {

Track Track::read(const std::string& out_dir) {
  Track tr;
  const std::string file = out_dir + "/particles.h5";
  std::vector<hsize_t> dims;
  tr.time = io::read_doubles(file, "time");
  tr.position = io::read_doubles(file, "position", &dims);
  tr.velocity = io::read_doubles(file, "velocity");
  tr.particles = dims.size() == 3 ? dims[1] : 0;
  return tr;
}

std::size_t Track::row_at(double t) const {
  std::size_t i = 0;
  while (i + 1 < time.size() && time[i] < t) ++i;
  return i;
}

double terminal_reynolds(const Track& tr, double d, double nu, double z_lo, double z_hi) {
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < tr.rows(); ++i) {
    const double z = tr.x(i, 0, 2);
    if (z >= z_lo && z <= z_hi) sum += tr.v(i, 0, 2), ++n;
  }
  return n > 0 ? std::abs(sum / n) * d / nu : 0.0;
}

double kissing_time(const Track& tr, double radius, double gap) {
  for (std::size_t i = 0; i < tr.rows(); ++i) {
    double d2 = 0.0;
    for (int a = 0; a < 3; ++a) d2 += std::pow(tr.x(i, 0, a) - tr.x(i, 1, a), 2);
    if (std::sqrt(d2) <= (2.0 + gap) * radius) return tr.time[i];
  }
  return -1.0;
}

}  // namespace porefrac::test
