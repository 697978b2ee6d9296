#include "scene/solid_spec.hpp"

#include "scene/limits.hpp"

#include <algorithm>
#include <cmath>

#include "effects/registry.hpp"
#include "run/units.hpp"

namespace porefrac::dem {
namespace {

using scene::TableReader;

const std::set<std::string> kFixable{"x", "y", "z", "rotation", "planar", "all"};
constexpr std::int64_t kMaxGridCells = 100000;

void check_inside(const TableReader& t, const SphereSpec& s, const scene::DomainSpec& d) {
  for (int a = 0; a < 3; ++a)
    if (s.position[a] - s.radius < 0.0 || s.position[a] + s.radius > d.size[a])
      t.fail("position", "sphere does not lie inside the box [0, domain.size]");
}

std::set<std::string> optional_set(const TableReader& t, const std::string& key,
                                   const std::set<std::string>& allowed,
                                   std::set<std::string> fallback) {
  if (!t.has(key)) return fallback;
  std::set<std::string> s = t.string_set(key);
  for (const auto& e : s)
    if (!allowed.count(e)) t.fail(key, "unknown entry '" + e + "'");
  return s;
}

void read_common(const TableReader& e, ParticleCommon& p) {
  p.radius = e.positive("radius");
  p.density = e.positive("density");
  p.velocity = e.vec3("velocity", {0.0, 0.0, 0.0});
  p.omega = e.vec3("omega", {0.0, 0.0, 0.0});
  p.fixed = optional_set(e, "fixed", kFixable, {});
}

template <class Spec, class Read>
std::vector<Spec> read_list(const TableReader& t, const std::string& key, Read read) {
  std::vector<Spec> out;
  if (!t.has(key)) return out;
  const std::size_t n = t.array_size(key);
  for (std::size_t i = 0; i < n; ++i) {
    TableReader e = t.element(key, i);
    Spec s;
    read_common(e, s);
    read(e, s);
    e.reject_unknown();
    out.push_back(s);
  }
  return out;
}

}  // namespace

static MotionSpec read_motion(const TableReader& m) {
  MotionSpec s;
  s.kind = m.string("kind");
  if (s.kind == "oscillation") {
    s.amplitude = m.vec3("amplitude");
    s.angular_amplitude = m.vec3("angular_amplitude", {0.0, 0.0, 0.0});
    s.frequency = m.positive("frequency");
  } else if (s.kind != "fixed" && s.kind != "velocity") {
    m.fail("kind", "'" + s.kind + "' is not fixed, velocity or oscillation");
  }
  m.reject_unknown();
  return s;
}

double expected_particle_speed(const scene::RunScene& run, const SolidSpec& solid) {
  const auto& g = run.domain.gravity;
  const double gravity = std::hypot(g[0], g[1], g[2]);
  double u = 0.0;
  for (const auto& s : solid.spheres) {
    u = std::max(u, std::hypot(s.velocity[0], s.velocity[1], s.velocity[2]));
    if (run.fluid_properties)
      u = std::max(u,
                   scene::stokes_terminal_speed(s.radius, s.density, run.fluid_properties->density,
                                                run.fluid_properties->viscosity, gravity));
  }
  return u;
}

SolidSpec read_solid(const TableReader& t, const scene::RunScene& run) {
  const scene::DomainSpec& domain = run.domain;
  SolidSpec s;
  s.effects = t.string_set("effects");
  for (const auto& e : s.effects) {
    const EffectRow* row = find_effect(e);
    if (!row) t.fail("effects", "unknown effect '" + e + "' (known: " + effect_names() + ")");
    if (row->needs_fluid && !run.has_fluid) t.fail("effects", "'" + e + "' needs a [fluid] table");
  }
  for (const auto& row : effect_registry())
    if (s.effects.count(row.name)) s.builders.push_back(row.read(t, run));
  const std::int64_t sub = t.integer("substeps", 1);
  if (sub < 1 || sub > 100000) t.fail("substeps", "must be in 1..100000");
  s.substeps = static_cast<int>(sub);
  s.max_initial_overlap = t.has("max_initial_overlap") ? t.positive("max_initial_overlap") : -1.0;

  s.spheres = read_list<SphereSpec>(t, "spheres", [&](const TableReader& e, SphereSpec& sp) {
    sp.position = e.vec3("position");
    check_inside(e, sp, domain);
  });
  s.prisms = read_list<PrismSpec>(t, "prisms", [](const TableReader& e, PrismSpec& p) {
    p.a = e.vec3("a");
    p.b = e.vec3("b");
    p.c = e.vec3("c");
    if (p.b[2] != p.a[2] || p.c[2] != p.a[2]) e.fail("c", "corners a, b, c must share one z");
    p.thickness = e.positive("thickness");
  });
  s.boxes = read_list<BoxSpec>(t, "boxes", [](const TableReader& e, BoxSpec& b) {
    b.centre = e.vec3("centre");
    b.size = e.vec3("size");
    for (double v : b.size)
      if (v <= 0.0) e.fail("size", "must be > 0");
    b.rotation = e.vec3("rotation", {0.0, 0.0, 0.0});
  });
  s.prism_grids =
      read_list<PrismGridSpec>(t, "prism_grid", [](const TableReader& e, PrismGridSpec& g) {
        g.origin = e.vec3("origin");
        g.cell = e.vec3("cell");
        for (double v : g.cell)
          if (v <= 0.0) e.fail("cell", "must be > 0");
        const std::int64_t nx = e.integer("nx"), ny = e.integer("ny");
        if (nx < 1 || nx > kMaxGridCells) e.fail("nx", "must be in 1..100000");
        if (ny < 1 || ny > kMaxGridCells) e.fail("ny", "must be in 1..100000");
        g.nx = static_cast<int>(nx);
        g.ny = static_cast<int>(ny);
        g.fix_left_x = e.boolean("fix_left_x", false);
      });
  if (t.has("sample")) {
    const TableReader e = t.table("sample");
    SampleSpec sp;
    read_common(e, sp);
    sp.geometry = read_sample_geometry(e, domain);
    sp.fix_left_x = e.boolean("fix_left_x", false);
    e.reject_unknown();
    s.sample = sp;
  }
  if (s.spheres.empty() && s.prisms.empty() && s.boxes.empty() && s.prism_grids.empty() &&
      !s.sample)
    t.fail("spheres",
           "at least one particle is needed (spheres, prisms, boxes, prism_grid or sample)");
  double particles = static_cast<double>(s.spheres.size() + s.prisms.size() + s.boxes.size());
  for (const auto& g : s.prism_grids) particles += 2.0 * g.nx * g.ny;
  if (s.sample) particles += static_cast<double>(s.sample->geometry.elements);
  if (particles > kMaxParticles)
    t.fail(s.prism_grids.empty() ? "spheres" : "prism_grid",
           "the scene has " + std::to_string(static_cast<long long>(particles)) +
               " particles, more than the limit of " +
               std::to_string(static_cast<long long>(kMaxParticles)));
  if (t.has("motion")) s.motion = read_motion(t.table("motion"));
  t.reject_unknown();
  return s;
}

}  // namespace porefrac::dem
