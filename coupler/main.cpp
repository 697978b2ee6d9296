// porefrac_coupler: the lock-step clock and failure-event log of a run.
// It reads only the shared part of the scene ([run], [domain]); each solver checks its own
// table. With --check it validates that part and prints the processes the scene needs, one line
// each: role and the executable the scene names for it.
#include <iostream>

#include "clock.hpp"
#include "run/state_file.hpp"

int main(int argc, char** argv) {
  using namespace porefrac;
  auto options = process::parse_process_options(argc, argv, "porefrac_coupler");
  scene::RunScene scene;
  try {
    scene = scene::load_run_scene(options.scene);
    // Checkpoints name the scene as it was read now; one of another build or scene is
    // refused before anything is written.
    options.scene_id = io::scene_for_checkpoints(options.scene, options.resume, "coupler");
  } catch (const scene::SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const io::CheckpointError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  if (options.check_only) {
    for (const auto& role : scene.roles())
      std::cout << role << " "
                << (role == scene::kSolidRole ? scene.run.solid_solver : scene.run.fluid_solver)
                << "\n";
    return 0;
  }
  process::die_with_parent();
  try {
    coupler::LockStepClock clock(scene, options);
    return clock.run();
  } catch (const std::exception& e) {
    std::cerr << "coupler: runtime failure: " << e.what() << "\n";
    return 1;
  }
}
