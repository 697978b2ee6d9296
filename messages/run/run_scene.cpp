#include "run/run_scene.hpp"

#include <cmath>
#include <string>

namespace porefrac::scene {
namespace {

// checkpoint_interval: a number of simulated seconds, or a string "N min" of wall minutes.
void read_checkpoint_interval(const TableReader& t, RunSpec& r) {
  const char* key = "checkpoint_interval";
  if (t.is_string(key)) {
    const std::string v = t.string(key);
    std::size_t used = 0;
    double minutes = -1.0;
    try {
      minutes = std::stod(v, &used);
    } catch (const std::exception&) {
    }
    const std::size_t at = v.find_first_not_of(' ', used);
    const std::string unit = used > 0 && at != std::string::npos ? v.substr(at) : "";
    if (!(minutes > 0.0 && minutes <= 1e6) || unit != "min")
      t.fail(key, "must be simulated seconds (a number) or wall minutes (\"30 min\")");
    r.checkpoint_wall = 60.0 * minutes;
    return;
  }
  r.checkpoint_simulated = t.number(key, 0.0);
  if (!(r.checkpoint_simulated >= 0.0) || !std::isfinite(r.checkpoint_simulated))
    t.fail(key, "must be >= 0 simulated seconds (0: no checkpoints) or wall minutes (\"30 min\")");
}

RunSpec read_run(const TableReader& t) {
  RunSpec r;
  r.dt = t.positive("dt");
  r.steps = t.steps("duration", t.positive("duration"), r.dt);
  r.output_every = t.steps("output_interval", t.positive("output_interval"), r.dt);
  const std::int64_t seed = t.integer("seed", 1);
  if (seed < 0) t.fail("seed", "must be >= 0");
  r.seed = static_cast<std::uint64_t>(seed);
  r.stall_timeout = t.number("stall_timeout", r.stall_timeout);
  if (r.stall_timeout < 0.0 || r.stall_timeout > 1e6)
    t.fail("stall_timeout", "must be in [0, 1e6] s (0: no limit on a step)");
  r.heartbeat_timeout = t.number("heartbeat_timeout", r.heartbeat_timeout);
  if (r.heartbeat_timeout < 1.0 || r.heartbeat_timeout > 3600.0)
    t.fail("heartbeat_timeout", "must be in [1, 3600] s");
  read_checkpoint_interval(t, r);
  r.solid_solver = t.string("solid_solver", r.solid_solver);
  r.fluid_solver = t.string("fluid_solver", r.fluid_solver);
  if (r.solid_solver.empty()) t.fail("solid_solver", "must name an executable");
  if (r.fluid_solver.empty()) t.fail("fluid_solver", "must name an executable");
  t.reject_unknown();
  return r;
}

DomainSpec read_domain(const TableReader& t) {
  DomainSpec d;
  d.size = t.vec3("size");
  for (double s : d.size)
    if (s <= 0.0) t.fail("size", "every extent must be > 0");
  d.gravity = t.vec3("gravity", {0.0, 0.0, 0.0});
  t.reject_unknown();
  return d;
}

}  // namespace

std::vector<std::string> RunScene::roles() const {
  std::vector<std::string> r;
  if (has_solid) r.push_back(kSolidRole);
  if (has_fluid) r.push_back(kFluidRole);
  return r;
}

void RunScene::fail(const std::string& key, const std::string& what) const {
  throw SceneError(file + ": key '" + key + "': " + what);
}

FluidProperties read_fluid_properties(const TableReader& fluid) {
  return FluidProperties{fluid.positive("density"), fluid.positive("viscosity")};
}

RunScene read_run_scene(const toml::table& root, const std::string& file) {
  const TableReader top(root, "", file);
  RunScene s;
  s.file = file;
  s.run = read_run(top.table("run"));
  s.domain = read_domain(top.table("domain"));
  s.has_solid = top.has(kSolidRole);
  s.has_fluid = top.has(kFluidRole);
  if (s.has_fluid) s.fluid_properties = read_fluid_properties(top.table(kFluidRole));
  if (s.has_solid) top.table(kSolidRole);  // must be a table; its keys are the solid's
  top.reject_unknown();
  if (!s.has_fluid && !s.has_solid) top.fail("solid", "a scene needs a [solid] or a [fluid] table");
  return s;
}

RunScene load_run_scene(const std::string& file) {
  return read_run_scene(parse_scene_file(file), file);
}

}  // namespace porefrac::scene
