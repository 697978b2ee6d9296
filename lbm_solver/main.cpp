// porefrac_lbm: the lattice Boltzmann (fluid) process.
#include <unistd.h>

#include <cstdlib>

#include "fluid_run.hpp"
#include "run/solver_main.hpp"

int main(int argc, char** argv) {
  using namespace porefrac;
  // OpenMP threads that spin while waiting would starve the other processes of a run (three
  // processes share two cores): make sure libgomp reads a passive policy at start-up.
  if (!std::getenv("OMP_WAIT_POLICY")) {
    setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
    execv("/proc/self/exe", argv);
  }
  return process::solver_main(
      argc, argv, "porefrac_lbm", "fluid",
      [](const std::string& file) { return lbm::load_fluid_scene(file, "porefrac_lbm"); },
      [](const lbm::FluidScene& s, const process::ProcessOptions& o) {
        return lbm::run_fluid(s, o);
      });
}
