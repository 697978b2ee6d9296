// porefrac_dem: the discrete element (solid) process.
#include "model.hpp"
#include "run/solver_main.hpp"
#include "solid_run.hpp"

int main(int argc, char** argv) {
  using namespace porefrac;
  return process::solver_main(
      argc, argv, "porefrac_dem", "solid",
      [](const std::string& file) {
        dem::SolidRun r{dem::load_solid_scene(file, "porefrac_dem"), nullptr};
        const dem::SolidScene& s = r.scene;
        if (!s.solid.motion.kind.empty())
          throw scene::SceneError(s.file +
                                  ": key 'solid.motion': porefrac_dem computes the motion; "
                                  "prescribed motion needs run.solid_solver = "
                                  "\"porefrac_prescribed\"");
        // Geometry, overlaps and stability are checked here, so --check catches them too.
        r.model = dem::build_model(s);
        return r;
      },
      [](dem::SolidRun& r, const process::ProcessOptions& o) {
        return dem::run_solid(r.scene, *r.model, o);
      });
}
