#include "scene/solid_scene.hpp"

namespace porefrac::dem {

namespace {

SolidScene read_solid_scene(const toml::table& root, const std::string& file,
                            const std::string& program) {
  SolidScene s;
  static_cast<scene::RunScene&>(s) = scene::read_run_scene(root, file);
  if (!s.has_solid) s.fail(scene::kSolidRole, "missing (" + program + " needs it)");
  const scene::TableReader top(root, "", file);
  s.solid = read_solid(top.table(scene::kSolidRole), s);
  return s;
}

}  // namespace

SolidScene load_solid_scene(const std::string& file, const std::string& program) {
  return read_solid_scene(scene::parse_scene_file(file), file, program);
}

SolidScene solid_scene_from_text(const std::string& text, const std::string& name) {
  return read_solid_scene(scene::parse_scene_text(text, name), name, name);
}

}  // namespace porefrac::dem
