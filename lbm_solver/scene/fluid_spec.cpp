#include "scene/fluid_spec.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "psm_permeability.hpp"
#include "run/units.hpp"
#include "scene/fluid_boundaries.hpp"
#include "scene/pressure_bounds.hpp"

namespace porefrac::lbm {
namespace {

using scene::TableReader;

// Cells along one axis: beyond any lattice that fits in memory, and far inside int.
constexpr double kMaxCellsPerAxis = 1 << 20;

// A number as %g (std::to_string prints small permeabilities as 0.000000).
std::string shortest(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

std::string one_of(const TableReader& t, const std::string& key, const std::string& fallback,
                   std::initializer_list<const char*> allowed) {
  const std::string v = t.string(key, fallback);
  std::string list;
  for (const char* a : allowed) {
    if (v == a) return v;
    list += std::string(list.empty() ? "" : ", ") + a;
  }
  t.fail(key, "'" + v + "' is not one of " + list);
}

// fluid.lattice.collision names a row of collision/registry.hpp. Every operator reads and
// checks its own keys, chosen or not, so a scene may switch operator and keep them.
Collision read_collision(const TableReader& t) {
  const std::string name = t.string("collision", collision_name(Collision{}));
  bool known = false;
  registry::for_each<Operators>(
      [&]<class Op, std::size_t>() { known = known || name == Op::kName; });
  if (!known) t.fail("collision", "'" + name + "' is not one of " + registry::names<Operators>());
  Collision chosen;
  registry::for_each<Operators>([&]<class Op, std::size_t>() {
    const Op op = Op::read(t);
    if (name == Op::kName) chosen = op;
  });
  return chosen;
}

// Populations of two grids with ghost layers and rows padded to cache lines (see Grid), plus
// coverage and output work per cell.
void check_memory(const TableReader& t, const FluidSpec& f) {
  const double value = f.precision == "single" ? 4.0 : 8.0, lead = 64.0 / value;
  const double row = std::ceil((f.cells[0] + lead + 1.0) / lead) * lead;
  const double cells = row * (f.cells[1] + 2.0) * (f.cells[2] + 2.0);
  const double bytes = cells * (2.0 * kQ * value + 64.0);
  const double have = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * sysconf(_SC_PAGE_SIZE);
  constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
  if (have > 0.0 && bytes > have) {
    char what[160];
    std::snprintf(what, sizeof what,
                  "a lattice of %d x %d x %d cells needs about %.1f GiB, more than the %.1f GiB "
                  "of this machine; raise dx or shrink domain.size",
                  f.cells[0], f.cells[1], f.cells[2], bytes / kGiB, have / kGiB);
    t.fail("dx", what);
  }
}

void read_cells(const TableReader& t, const scene::RunSpec& run, const scene::DomainSpec& domain,
                FluidSpec& f) {
  for (int a = 0; a < 3; ++a) {
    const double n = domain.size[a] / f.dx;
    const long cells = std::lround(n);
    if (!(n < kMaxCellsPerAxis))
      t.fail("dx", "gives " + std::to_string(static_cast<long long>(std::min(n, 1e18))) +
                       " cells along an axis, more than the limit of " +
                       std::to_string(static_cast<long long>(kMaxCellsPerAxis)));
    if (cells < 3 || std::abs(n - static_cast<double>(cells)) > 1e-6 * n)
      t.fail("dx", "domain.size must be a whole number (>= 3) of cells in every direction");
    f.cells[a] = static_cast<int>(cells);
  }
  check_memory(t, f);
  f.tau = scene::relaxation_time(f.viscosity, f.dx, run.dt);
  // tau -> 0.5 is zero lattice viscosity: BGK loses stability well before it.
  if (f.tau < scene::kMinTau)
    t.fail("dx", "with fluid.viscosity gives tau = " + std::to_string(f.tau) + " < " +
                     std::to_string(scene::kMinTau) +
                     " after unit conversion; raise viscosity or run.dt, or lower dx");
}

void read_output(const TableReader& t, const scene::RunSpec& run, const scene::DomainSpec& domain,
                 FluidSpec& f) {
  if (t.has("output_interval"))
    f.output_every = t.steps("output_interval", t.positive("output_interval"), run.dt);
  f.output_min = t.vec3("output_min", {0.0, 0.0, 0.0});
  f.output_max = t.vec3("output_max", domain.size);
  for (int a = 0; a < 3; ++a)
    if (f.output_min[a] < 0.0 || f.output_max[a] > domain.size[a] ||
        f.output_min[a] >= f.output_max[a])
      t.fail("output_min",
             "the crop box [output_min, output_max] must be a non-empty part of "
             "the domain");
  const std::int64_t stride = t.integer("output_stride", 1);
  if (stride < 1) t.fail("output_stride", "must be >= 1");
  f.output_stride = static_cast<int>(stride);
}

// [fluid.lattice]: the numerics of this solver.
void read_lattice(const TableReader& t, const scene::RunSpec& run, const scene::DomainSpec& domain,
                  FluidSpec& f) {
  f.dx = t.positive("dx");
  f.collision = read_collision(t);
  f.precision = one_of(t, "precision", f.precision, {"double", "single"});
  const std::int64_t depth = t.integer("solid_sampling_depth", f.sampling_depth);
  if (depth < 0 || depth > 6) t.fail("solid_sampling_depth", "must be in 0..6");
  f.sampling_depth = static_cast<int>(depth);
  f.particle_shape = one_of(t, "particle_shape", f.particle_shape, {"dilated", "core"});
  f.weight_is_fraction =
      one_of(t, "solid_weight", "noble_torczynski", {"noble_torczynski", "fraction"}) == "fraction";
  const std::string op =
      one_of(t, "solid_operator", kSolidOperatorNames[0],
             {kSolidOperatorNames[0], kSolidOperatorNames[1], kSolidOperatorNames[2]});
  for (int i = 0; i < 3; ++i)
    if (op == kSolidOperatorNames[i]) f.solid_operator = static_cast<SolidOperator>(i);
  f.velocity_scale = t.number("velocity_scale", 0.0);
  if (f.velocity_scale < 0.0) t.fail("velocity_scale", "must be >= 0");
  f.max_mach = t.number("max_mach", f.max_mach);
  if (f.max_mach <= 0.0 || f.max_mach > 0.5) t.fail("max_mach", "must be in (0, 0.5]");
  f.average_force = t.boolean("average_force", f.average_force);
  f.interior_fluid_correction = t.boolean("interior_fluid_correction", f.interior_fluid_correction);
  const std::string interiors = one_of(t, "solid_interiors", kSolidInteriorsNames[0],
                                       {kSolidInteriorsNames[0], kSolidInteriorsNames[1]});
  f.solid_interiors =
      interiors == kSolidInteriorsNames[0] ? SolidInteriors::kSkipStatic : SolidInteriors::kUpdate;
  f.channel_gamma = t.number("channel_gamma", 0.0);
  if (f.channel_gamma < 0.0 || f.channel_gamma > 1.0) t.fail("channel_gamma", "must be in [0, 1]");
  f.open_broken_channels = t.boolean("open_broken_channels", f.open_broken_channels);
  f.channel_drag_to_grains = t.boolean("channel_drag_to_grains", f.channel_drag_to_grains);
  f.max_density_variation = t.number("max_density_variation", f.max_density_variation);
  if (!(f.max_density_variation > 0.0 && f.max_density_variation <= 0.2))
    t.fail("max_density_variation", "must be in (0, 0.2]");
  read_cells(t, run, domain, f);
  if (t.has("channel_permeability")) {
    if (t.has("channel_gamma"))
      t.fail("channel_permeability", "give channel_gamma or channel_permeability, not both");
    f.channel_permeability = t.positive("channel_permeability");
    f.channel_gamma = gamma_for_permeability(t, "channel_permeability", f);
  }
  t.reject_unknown();
}

void check_pressures(const TableReader& t, const scene::RunSpec& run, const FluidSpec& f) {
  const PressureBounds b = pressure_bounds(f, run);
  if (b.density_variation > f.max_density_variation)
    t.fail("lattice.max_density_variation",
           "the pressure conditions differ by " + std::to_string(b.delta_p) +
               " Pa, a lattice density variation of " + std::to_string(b.density_variation) +
               " above the bound " + std::to_string(f.max_density_variation) +
               "; lower the pressures, or lower run.dt (the lattice compressibility scales "
               "with (dx/dt)^2)");
}

}  // namespace

double gamma_for_permeability(const TableReader& t, const std::string& key, const FluidSpec& f) {
  const double gamma = channel_gamma_for(t.positive(key), f.solid_weight(), f.dx);
  if (!(gamma > 0.0 && gamma < 1.0))
    t.fail(key, "is below what a partly solid cell can give at this dx and tau (nu dx^2 / 2 = " +
                    shortest((f.tau - 0.5) / 3.0 * f.dx * f.dx / 2.0) + " m^2)");
  return gamma;
}

FluidSpec read_fluid(const TableReader& t, const scene::RunSpec& run,
                     const scene::DomainSpec& domain) {
  FluidSpec f;
  const scene::FluidProperties matter = scene::read_fluid_properties(t);
  f.density = matter.density;
  f.viscosity = matter.viscosity;
  read_lattice(t.table("lattice"), run, domain, f);
  f.body_force = t.vec3("body_force", {0.0, 0.0, 0.0});
  read_output(t, run, domain, f);
  read_boundaries(t, scene::LatticeUnits{f.dx, run.dt, f.density}, domain, f);
  read_probes(t, run, domain, f);
  read_static_solids(t, f);
  f.pressure_ramp = t.number("pressure_ramp", 0.0);
  if (f.pressure_ramp < 0.0) t.fail("pressure_ramp", "must be >= 0 (s)");
  check_pressures(t, run, f);
  t.reject_unknown();
  return f;
}

}  // namespace porefrac::lbm
