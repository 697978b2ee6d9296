#include "scene/fluid_boundaries.hpp"

#include <cmath>
#include <set>

#include "run/faces.hpp"

namespace porefrac::lbm {
namespace {

using scene::kFaceNames;
using scene::TableReader;

int face_index(const TableReader& t, const std::string& key, const std::string& name) {
  if (const auto i = scene::face_index(name)) return *i;
  t.fail(key, "'" + name + "' is not a face (" + scene::kFaceList + ")");
}

// A condition given as a name ("wall") or a table ({type = "pressure", pressure = 1e3}).
BoundarySpec read_condition(const TableReader& parent, const std::string& key) {
  BoundarySpec b;
  if (!parent.is_table(key)) {
    b.type = parent.string(key);
    if (b.type != "wall" && b.type != "free_slip" && b.type != "periodic")
      parent.fail(key, "'" + b.type +
                           "' is not a boundary (wall, free_slip, periodic, or a table with "
                           "type = \"velocity\" or \"pressure\")");
    return b;
  }
  const TableReader c = parent.table(key);
  b.type = c.string("type");
  if (b.type == "velocity")
    b.velocity = c.vec3("velocity");
  else if (b.type == "pressure")
    b.pressure = c.number("pressure");
  else
    c.fail("type", "'" + b.type + "' is not velocity or pressure");
  c.reject_unknown();
  return b;
}

InletSpec read_inlet(const TableReader& e, const scene::DomainSpec& domain, double dx) {
  InletSpec in;
  in.face = face_index(e, "face", e.string("face"));
  in.condition.type = e.string("type");
  if (in.condition.type == "pressure")
    in.condition.pressure = e.number("pressure");
  else if (in.condition.type == "velocity")
    in.condition.velocity = e.vec3("velocity");
  else
    e.fail("type", "'" + in.condition.type + "' is not pressure or velocity");
  in.min = e.vec2("min");
  in.max = e.vec2("max");
  int n = 0;
  for (int a = 0; a < 3; ++a) {
    if (a == in.face / 2) continue;
    if (in.min[n] < 0.0 || in.max[n] > domain.size[a] + 1e-12 || in.min[n] >= in.max[n])
      e.fail("min", "the region [min, max] must be a non-empty part of the face");
    in.lo[n] = static_cast<int>(std::lround(in.min[n] / dx));
    in.hi[n] = static_cast<int>(std::lround(in.max[n] / dx));
    if (in.hi[n] <= in.lo[n])
      e.fail("max", "the region is narrower than one cell (fluid.lattice.dx)");
    ++n;
  }
  e.reject_unknown();
  return in;
}

bool overlap(const InletSpec& a, const InletSpec& b) {
  return a.face == b.face && a.lo[0] < b.hi[0] && b.lo[0] < a.hi[0] && a.lo[1] < b.hi[1] &&
         b.lo[1] < a.hi[1];
}

}  // namespace

void read_boundaries(const TableReader& t, const scene::DomainSpec& domain, FluidSpec& f) {
  if (t.has("boundaries")) {
    const TableReader b = t.table("boundaries");
    for (int i = 0; i < scene::kFaces; ++i)
      if (b.has(kFaceNames[i])) f.faces[i] = read_condition(b, kFaceNames[i]);
    b.reject_unknown();
    for (int a = 0; a < 3; ++a)
      if ((f.faces[2 * a].type == "periodic") != (f.faces[2 * a + 1].type == "periodic"))
        b.fail(kFaceNames[2 * a], "periodic must be set on both faces of an axis");
  }
  if (!t.has("inlets")) return;
  for (std::size_t i = 0; i < t.array_size("inlets"); ++i) {
    const TableReader e = t.element("inlets", i);
    InletSpec in = read_inlet(e, domain, f.dx);
    if (f.faces[in.face].type == "periodic")
      e.fail("face", "an inlet cannot lie on a periodic face");
    for (std::size_t j = 0; j < f.inlets.size(); ++j)
      if (overlap(in, f.inlets[j]))
        e.fail("min", "overlaps fluid.inlets[" + std::to_string(j) + "]");
    f.inlets.push_back(in);
  }
}

void read_probes(const TableReader& t, const scene::RunSpec& run, const scene::DomainSpec& domain,
                 FluidSpec& f) {
  if (t.has("probe_interval"))
    f.probe_every = t.steps("probe_interval", t.positive("probe_interval"), run.dt);
  if (!t.has("probes")) return;
  std::set<std::string> names;
  for (std::size_t i = 0; i < t.array_size("probes"); ++i) {
    const TableReader e = t.element("probes", i);
    ProbeSpec p;
    p.name = e.string("name");
    if (p.name.empty() || !names.insert(p.name).second)
      e.fail("name", "probe names must be non-empty and unique");
    p.position = e.vec3("position");
    for (int a = 0; a < 3; ++a)
      if (p.position[a] < 0.0 || p.position[a] > domain.size[a])
        e.fail("position", "probe lies outside the domain [0, domain.size]");
    e.reject_unknown();
    f.probes.push_back(p);
  }
}

void read_static_solids(const TableReader& t, FluidSpec& f) {
  if (!t.has("solids")) return;
  for (std::size_t i = 0; i < t.array_size("solids"); ++i) {
    const TableReader e = t.element("solids", i);
    StaticSolidSpec s;
    s.shape = e.string("shape");
    if (s.shape == "box") {
      s.min = e.vec3("min");
      s.max = e.vec3("max");
      for (int a = 0; a < 3; ++a)
        if (s.min[a] >= s.max[a]) e.fail("max", "must exceed min on every axis");
    } else if (s.shape == "sphere") {
      s.centre = e.vec3("centre");
      s.radius = e.positive("radius");
    } else {
      e.fail("shape", "'" + s.shape + "' is not box or sphere");
    }
    s.gamma = e.number("gamma", 1.0);
    if (s.gamma <= 0.0 || s.gamma > 1.0) e.fail("gamma", "must be in (0, 1]");
    e.reject_unknown();
    f.solids.push_back(s);
  }
}

}  // namespace porefrac::lbm
