#pragma once
// The [solid.sample] geometry keys: the outline of a rock sample, an injection hole cut out of
// it, a pre-existing crack, and how finely to mesh it (see launch/scenes/README.md).
// The particle keys of that table (radius, density, fixed, fix_left_x) are read by the caller.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "run/run_scene.hpp"
#include "run/toml_reader.hpp"

namespace porefrac::dem {

struct SampleHole {
  Eigen::Vector2d centre{0.0, 0.0};
  double radius = 0.0;
};

struct SampleGeometry {
  std::vector<Eigen::Vector2d> outline;                 // simple polygon, counter-clockwise, m
  std::optional<SampleHole> hole;                       // disc cut out of the outline
  std::optional<std::array<Eigen::Vector2d, 2>> crack;  // pre-existing crack segment
  std::int64_t elements = 0;      // target triangle count; 0: element_size is given
  double element_size = 0.0;      // upper bound on edge length, m (with elements = 0)
  double boundary_spacing = 0.0;  // longest boundary segment, m; 0: the element size bound
  double min_angle_deg = 20.7;    // mesher quality bound
  std::uint64_t mesh_seed = 0;    // 0: the plain mesh; else a deterministic perturbation
  double z0 = 0.0;
  double thickness = 0.0;
};

// A geometry or mesh the mesher cannot make; `key` is the scene key to blame.
struct SampleError : std::invalid_argument {
  SampleError(std::string k, const std::string& what)
      : std::invalid_argument(what), key(std::move(k)) {}
  std::string key;
};

// Reads (and checks) the geometry keys of t; every bad value is t.fail(key, ...).
SampleGeometry read_sample_geometry(const scene::TableReader& t, const scene::DomainSpec& domain);

}  // namespace porefrac::dem
