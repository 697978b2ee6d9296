#pragma once
// The life of a solver process, shared by every solver executable: parse the command line,
// load and check the scene (exit 2 with one line on bad input, before anything is written),
// check the checkpoint of --resume the same way, stop there with --check, otherwise run, mapping an
// aborted run or a runtime failure to 1.
#include <iostream>
#include <optional>
#include <string>

#include "run/process_options.hpp"
#include "run/state_file.hpp"
#include "run/toml_reader.hpp"

namespace porefrac::process {

// load(scene_file) reads and validates what this solver needs (throwing scene::SceneError)
// and returns its prepared state; run(state, options) returns the exit status.
template <class Load, class Run>
int solver_main(int argc, char** argv, const std::string& program, const std::string& role,
                Load load, Run run) {
  ProcessOptions options = parse_process_options(argc, argv, program);
  std::optional<decltype(load(options.scene))> state;
  try {
    state.emplace(load(options.scene));
    // Checkpoints name the scene as it was read now, whatever happens to the file later; one
    // of another build, scene or role is refused before anything is written.
    options.scene_id = io::scene_for_checkpoints(options.scene, options.resume, role);
  } catch (const scene::SceneError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const io::CheckpointError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  }
  if (options.check_only) return 0;
  die_with_parent();
  try {
    return run(*state, options);
  } catch (const RunAborted& e) {
    std::cerr << role << ": stopped: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << role << ": runtime failure: " << e.what() << "\n";
  }
  return 1;
}

}  // namespace porefrac::process
