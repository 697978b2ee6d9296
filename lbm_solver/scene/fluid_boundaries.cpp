#include "scene/fluid_boundaries.hpp"

#include <cmath>
#include <optional>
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

// The conditions of the registry that are named by a string (no keys), or by a table with
// keys; nullopt if `name` is none of them.
template <bool WithKeys>
std::optional<FaceCondition> make_condition(const std::string& name, const TableReader& t,
                                            const scene::LatticeUnits& u) {
  std::optional<FaceCondition> c;
  registry::for_each<Conditions>([&]<class C, std::size_t>() {
    if (C::kKeys.empty() != WithKeys && name == C::kName) c = C::read(t, u);
  });
  return c;
}
template <bool WithKeys>
std::string condition_names(const std::string& last, const std::string& quote = "") {
  return registry::names<Conditions>([]<class C>() { return C::kKeys.empty() != WithKeys; }, last,
                                     quote);
}

// A condition given as a name ("wall") or a table ({type = "pressure", pressure = 1e3}).
FaceCondition read_condition(const TableReader& parent, const std::string& key,
                             const scene::LatticeUnits& u) {
  if (!parent.is_table(key)) {
    const std::string name = parent.string(key);
    if (const auto c = make_condition<false>(name, parent, u)) return *c;
    parent.fail(key, "'" + name + "' is not a boundary (" + condition_names<false>(", ") +
                         ", or a table with type = " + condition_names<true>(" or ", "\"") + ")");
  }
  const TableReader t = parent.table(key);
  const std::string type = t.string("type");
  const auto c = make_condition<true>(type, t, u);
  if (!c) t.fail("type", "'" + type + "' is not " + condition_names<true>(" or "));
  t.reject_unknown();
  return *c;
}

// Conditions with keys may hold on part of a face.
InletSpec read_inlet(const TableReader& e, const scene::LatticeUnits& u,
                     const scene::DomainSpec& domain, double dx) {
  InletSpec in;
  in.face = face_index(e, "face", e.string("face"));
  const std::string type = e.string("type");
  const auto c = make_condition<true>(type, e, u);
  if (!c) e.fail("type", "'" + type + "' is not " + condition_names<true>(" or "));
  in.condition = *c;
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

void read_boundaries(const TableReader& t, const scene::LatticeUnits& units,
                     const scene::DomainSpec& domain, FluidSpec& f) {
  if (t.has("boundaries")) {
    const TableReader b = t.table("boundaries");
    for (int i = 0; i < scene::kFaces; ++i)
      if (b.has(kFaceNames[i])) f.faces[i] = read_condition(b, kFaceNames[i], units);
    b.reject_unknown();
    for (int a = 0; a < 3; ++a) {
      const FaceCondition &lo = f.faces[2 * a], &hi = f.faces[2 * a + 1];
      if (paired(lo) != paired(hi))
        b.fail(kFaceNames[2 * a], std::string(registry::name_of(paired(lo) ? lo : hi)) +
                                      " must be set on both faces of an axis");
    }
  }
  if (!t.has("inlets")) return;
  for (std::size_t i = 0; i < t.array_size("inlets"); ++i) {
    const TableReader e = t.element("inlets", i);
    InletSpec in = read_inlet(e, units, domain, f.dx);
    if (paired(f.faces[in.face]))
      e.fail("face", std::string("an inlet cannot lie on a ") +
                         registry::name_of(f.faces[in.face]) + " face");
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
    if (e.has("permeability")) {  // a property of the material, as channel_permeability
      if (e.has("gamma")) e.fail("permeability", "give gamma or permeability, not both");
      s.gamma = gamma_for_permeability(e, "permeability", f);
    }
    if (e.boolean("like_channels", false)) {  // the bonds' channels' material, wherever it is set
      if (e.has("gamma") || e.has("permeability"))
        e.fail("like_channels", "give one of gamma, permeability and like_channels");
      if (f.channel_gamma <= 0.0)
        e.fail("like_channels",
               "the scene has no flow channels (fluid.lattice.channel_gamma or "
               "channel_permeability)");
      s.gamma = f.channel_gamma;
    }
    e.reject_unknown();
    f.solids.push_back(s);
  }
}

}  // namespace porefrac::lbm
