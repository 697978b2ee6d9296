#include "scene/solid_scene.hpp"

namespace porefrac::dem {

SolidScene load_solid_scene(const std::string& file, const std::string& program) {
  const toml::table root = scene::parse_scene_file(file);
  SolidScene s;
  static_cast<scene::RunScene&>(s) = scene::read_run_scene(root, file);
  if (!s.has_solid) s.fail(scene::kSolidRole, "missing (" + program + " needs it)");
  const scene::TableReader top(root, "", file);
  s.solid = read_solid(top.table(scene::kSolidRole), s.domain, s.has_fluid);
  return s;
}

}  // namespace porefrac::dem
