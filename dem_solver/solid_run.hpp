#pragma once
// The solid process: owns the particles, publishes SHAPES (and BONDS) once and KINEMATICS
// every step, applies the fluid's HYDRO loads, integrates with DEM substeps and reports bond
// failures on FAILURE before its DONE.
#include "model.hpp"
#include "run/process_options.hpp"
#include "scene/solid_scene.hpp"

namespace porefrac::dem {

// What the solid process prepares before it runs (and what --check validates).
struct SolidRun {
  SolidScene scene;
  std::unique_ptr<Model> model;
};

// Advances the model by one coupled step of length dt starting at time t (substeps included).
void advance(Model& model, double t, double dt, int substeps);

// Runs the whole solid side of a scene; returns the process exit status.
int run_solid(const SolidScene& scene, Model& model, const process::ProcessOptions& options);

}  // namespace porefrac::dem
