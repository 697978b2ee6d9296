#pragma once
// Everything the solid process simulates, built from the scene and checked once: bodies,
// bonds and thresholds, walls and effects, the substep and its stability estimate.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bonds/bonds.hpp"
#include "effects/effect.hpp"
#include "sample/sample_model.hpp"
#include "scene/solid_scene.hpp"

namespace porefrac::dem {

struct Model {
  Bodies bodies;
  std::vector<std::string> keys;  // scene key of each body, for messages
  Bonds bonds;
  HydroLoads hydro;
  std::vector<std::unique_ptr<Effect>> effects;
  double substep = 0.0;               // s
  double critical = 0.0;              // s, stability estimate of the stiffest contact or bond
  std::vector<std::string> log;       // lines for the run log (sizes, thresholds, stability)
  std::optional<SampleModel> sample;  // the scene's [solid.sample], meshed
  std::size_t most_contacts = 0;      // most contact points touching at once so far

  // The stability estimate for the bodies as they are now (s); stiffest names what limits it.
  double stability_estimate(std::string& stiffest) const;
  // Redoes the estimate when more contact points touch than ever before, by 5 % (contacts that form
  // after t = 0: a denser packing is stiffer than the start). Returns a warning naming the step
  // when the substep has come to exceed it, else an empty string.
  std::string recheck_stability(std::int64_t step);
  // Checkpoint: the bodies' motion, which bonds hold, the last hydrodynamic loads, the
  // stability record and every effect's state. The rest is rebuilt from the scene.
  void save(io::StateWriter& out) const;
  void load(io::StateReader& in);
};

// Bodies of the scene's particle tables (spheres, prisms, boxes, prism grids, the sample), in
// that order; the meshed sample, if any, is returned. Throws scene::SceneError naming the file
// and key of a bad particle or a sample that cannot be meshed.
std::optional<SampleModel> add_scene_bodies(const SolidScene& scene, Bodies& bodies,
                                            std::vector<std::string>& keys);

// Builds and validates the whole model; throws scene::SceneError (exit 2) naming the file and
// key for degenerate or non-convex particles, overlaps beyond the tolerance, particles outside
// the box, bad heterogeneity, or a substep above the stability estimate.
std::unique_ptr<Model> build_model(const SolidScene& scene);

[[noreturn]] void scene_fail(const SolidScene& scene, const std::string& key,
                             const std::string& what);

}  // namespace porefrac::dem
