#pragma once
// Scene-file helpers for tests: write a TOML text to a temporary file, edit a known-good
// text, and collect the one-line error a loader throws.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "run/toml_reader.hpp"

namespace porefrac::testing {

inline std::string write_scene(const std::string& text) {
  static int counter = 0;
  const auto path =
      std::filesystem::temp_directory_path() /
      ("porefrac_scene_" + std::to_string(getpid()) + "_" + std::to_string(counter++) + ".toml");
  std::ofstream(path) << text;
  return path.string();
}

// `base` with the first occurrence of `from` replaced by `to`.
inline std::string edit(const std::string& base, const std::string& from, const std::string& to) {
  const auto at = base.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  std::string s = base;
  return at == std::string::npos ? s : s.replace(at, from.size(), to);
}

// Loads `text` with load(path) and returns the error message (empty if it loaded); the
// message must start with the file's path.
template <class Load>
std::string error_of(const std::string& text, Load load) {
  const std::string path = write_scene(text);
  try {
    load(path);
  } catch (const scene::SceneError& e) {
    const std::string msg = e.what();
    EXPECT_EQ(msg.find(path), 0u) << "message must start with the file: " << msg;
    return msg;
  }
  return "";
}

// A coupled scene every loader accepts: one sphere settling in a closed box of fluid.
inline const std::string kGoodScene = R"(
[run]
dt = 2.5e-4
duration = 0.01
output_interval = 0.0025
[domain]
size = [0.008, 0.008, 0.012]
gravity = [0.0, 0.0, -9.81]
[fluid]
density = 1000.0
viscosity = 1.0e-4
[fluid.lattice]
dx = 5.0e-4
[solid]
effects = ["gravity", "buoyancy", "hydrodynamics", "wall_contact"]
wall_stiffness = 50.0
[[solid.spheres]]
radius = 1.5e-3
density = 1500.0
position = [0.004, 0.004, 0.006]
)";

}  // namespace porefrac::testing
