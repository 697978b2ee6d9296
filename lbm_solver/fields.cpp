#include "fields.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "collide_stream.hpp"
#include "psm_cell.hpp"
#include "run/h5_series.hpp"
#include "run/output_names.hpp"
#include "run/xdmf.hpp"

namespace porefrac::lbm {

template <class T>
void cell_state(const Grid<T>& g, std::size_t cell, const double accel[3], double& rho,
                double u[3]) {
  double fi[kQ];
  g.gather(cell, fi);
  moments(fi, rho, u);
  // Divides, where the kernel multiplies by 1/rho: the output's bits depend on it.
  for (int a = 0; a < 3; ++a) u[a] = (u[a] + 0.5 * rho * accel[a]) / rho;
}

template <class T>
FluidFields compute_fields(const Grid<T>& g, const Coverage& cov,
                           const std::vector<ParticleMotion>& particles, const double accel[3],
                           const scene::LatticeUnits& units, const FieldWindow& w) {
  const auto e = w.extent();
  const std::size_t n = static_cast<std::size_t>(e[0]) * e[1] * e[2];
  FluidFields out{std::vector<double>(n), std::vector<double>(3 * n), std::vector<double>(n, 0.0)};
  std::size_t o = 0;
  for (int k = w.lo[2]; k < w.hi[2]; k += w.stride)
    for (int j = w.lo[1]; j < w.hi[1]; j += w.stride)
      for (int i = w.lo[0]; i < w.hi[0]; i += w.stride, ++o) {
        const std::size_t c = g.index(i, j, k);
        double rho, u[3];
        cell_state(g, c, accel, rho, u);
        out.pressure[o] = units.to_si_pressure(gauge_pressure(rho));
        for (int a = 0; a < 3; ++a) out.velocity[3 * o + a] = units.to_si_velocity(u[a]);
        const std::int32_t s = cov.slot.empty() ? -1 : cov.slot[c];
        if (s >= 0) {
          double gamma = 0.0;
          for (std::uint32_t l = cov.begin[s]; l < cov.begin[s + 1]; ++l)
            gamma += cov.links[l].gamma;
          out.solid_fraction[o] = std::min(1.0, gamma);
          // A fully covered cell holds no fluid: the scheme's value there flips between u and
          // 2 v_s - u every step, so the solids' (gamma-weighted) velocity is written instead.
          if (gamma >= 1.0) {
            const double centre[3] = {i + 0.5, j + 0.5, k + 0.5};
            double vs[3] = {0.0, 0.0, 0.0};
            for (std::uint32_t l = cov.begin[s]; l < cov.begin[s + 1]; ++l) {
              double v[3];
              link_solid_velocity(cov.links[l], particles, centre, v);
              for (int a = 0; a < 3; ++a) vs[a] += cov.links[l].gamma * v[a];
            }
            for (int a = 0; a < 3; ++a)
              out.velocity[3 * o + a] = units.to_si_velocity(vs[a] / gamma);
          }
        }
      }
  return out;
}

FieldWriter::FieldWriter(std::string dir, const FieldWindow& w, double dx)
    : dir_(std::move(dir)), cells_(w.extent()), spacing_(w.stride * dx) {
  // Cell (lo + m * stride) has its centre at (lo + m * stride + 1/2) dx: the XDMF cell of
  // index m spans [origin + m * spacing, origin + (m+1) * spacing).
  for (int a = 0; a < 3; ++a) origin_[a] = (w.lo[a] + 0.5) * dx - 0.5 * spacing_;
}

void FieldWriter::write(std::int64_t step, double time, const FluidFields& f) {
  char name[32];
  std::snprintf(name, sizeof name, "fluid_%06lld.h5", static_cast<long long>(step));
  const hsize_t nz = cells_[2], ny = cells_[1], nx = cells_[0];
  io::write_fields(dir_ + "/" + name,
                   {{io::fluid::kPressure, {nz, ny, nx}, f.pressure.data()},
                    {io::fluid::kVelocity, {nz, ny, nx, 3}, f.velocity.data()},
                    {io::fluid::kSolidFraction, {nz, ny, nx}, f.solid_fraction.data()}});
  written_.emplace_back(time, name);
  std::vector<io::FluidSnapshot> snaps;
  for (const auto& [t, file] : written_) snaps.push_back({t, file});
  io::write_fluid_xdmf(dir_ + "/fluid.xdmf", snaps, cells_, origin_, spacing_);
}

void FieldWriter::save(io::StateWriter& out) const {
  out.tag("fluid snapshots");
  std::vector<double> times;
  std::vector<std::string> files;
  for (const auto& [t, file] : written_) {
    times.push_back(t);
    files.push_back(file);
  }
  out.put(times);
  out.put(files);
}

void FieldWriter::load(io::StateReader& in) {
  in.tag("fluid snapshots");
  std::vector<double> times;
  std::vector<std::string> files;
  in.get(times);
  in.get(files);
  if (times.size() != files.size())
    throw io::CheckpointError("checkpoint lists fluid snapshots and times of different lengths");
  written_.clear();
  for (std::size_t i = 0; i < times.size(); ++i) written_.emplace_back(times[i], files[i]);
}

template <class T>
std::string locate_blowup(const Grid<T>& g, double dx) {
  const double none[3] = {0.0, 0.0, 0.0};
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        double rho, u[3];
        cell_state(g, g.index(i, j, k), none, rho, u);
        const double speed = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
        std::ostringstream s;
        if (!(rho > kMinDensity && rho < kMaxDensity))
          s << "lattice density = " << rho << " outside (" << kMinDensity << ", " << kMaxDensity
            << ")";
        else if (!(speed < kMaxSpeed))
          s << "lattice speed = " << speed << " above " << kMaxSpeed;
        else
          continue;
        s << " at cell (" << i << ", " << j << ", " << k << "), x = (" << (i + 0.5) * dx << ", "
          << (j + 0.5) * dx << ", " << (k + 0.5) * dx << ") m";
        return s.str();
      }
  return "";
}

template void cell_state(const Grid<float>&, std::size_t, const double*, double&, double*);
template void cell_state(const Grid<double>&, std::size_t, const double*, double&, double*);
template FluidFields compute_fields(const Grid<float>&, const Coverage&,
                                    const std::vector<ParticleMotion>&, const double*,
                                    const scene::LatticeUnits&, const FieldWindow&);
template FluidFields compute_fields(const Grid<double>&, const Coverage&,
                                    const std::vector<ParticleMotion>&, const double*,
                                    const scene::LatticeUnits&, const FieldWindow&);
template std::string locate_blowup(const Grid<float>&, double);
template std::string locate_blowup(const Grid<double>&, double);

}  // namespace porefrac::lbm
