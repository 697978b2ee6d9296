#pragma once
// The scene as a solid process reads it: the shared part ([run], [domain], the physical fluid)
// and its own [solid] table. See launch/scenes/README.md.
#include "run/run_scene.hpp"
#include "scene/solid_spec.hpp"

namespace porefrac::dem {

struct SolidScene : scene::RunScene {
  SolidSpec solid;
};

// Reads and validates; throws scene::SceneError naming the file and key (also when the
// scene has no [solid] table: `program` needs one).
SolidScene load_solid_scene(const std::string& file, const std::string& program);
// The same for a scene given as TOML text (benchmarks, tests); `name` stands for the file.
SolidScene solid_scene_from_text(const std::string& text, const std::string& name);

}  // namespace porefrac::dem
