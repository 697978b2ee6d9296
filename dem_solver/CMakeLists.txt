add_library(porefrac_dem_lib
  body.cpp
  integrator.cpp
  model.cpp
  model_bodies.cpp
  messages_out.cpp
  particle_writer.cpp
  solid_run.cpp
  scene/solid_spec.cpp
  scene/solid_scene.cpp
  shapes/polyhedron.cpp
  shapes/mass_properties.cpp
  contact/features.cpp
  contact/contact_law.cpp
  contact/linear_spring.cpp
  contact/law_registry.cpp
  contact/neighbor_list.cpp
  bonds/bond_finder.cpp
  bonds/weibull.cpp
  effects/body_loads.cpp
  effects/wall_contact.cpp
  effects/particle_contact.cpp
  effects/cohesion.cpp
  effects/registry.cpp
  sample/sample_geometry.cpp
  sample/boundary.cpp
  sample/grains.cpp
  sample/sample_file.cpp
  sample/sample_model.cpp)
target_include_directories(porefrac_dem_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(porefrac_dem_lib PUBLIC porefrac_transport porefrac_run
                      Eigen3::Eigen OpenMP::OpenMP_CXX)

# CGAL 5 is header-only (it needs GMP). Only sample/mesher.cpp includes it, compiled on its own
# so that CGAL's flags (-frounding-math) stay off the rest of the solver.
find_package(CGAL REQUIRED)
add_library(porefrac_sample_mesher OBJECT sample/mesher.cpp)
target_include_directories(porefrac_sample_mesher PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(porefrac_sample_mesher PRIVATE porefrac_run Eigen3::Eigen CGAL::CGAL)
target_link_libraries(porefrac_dem_lib PRIVATE porefrac_sample_mesher)

add_executable(porefrac_dem main.cpp)
target_link_libraries(porefrac_dem PRIVATE porefrac_dem_lib)

add_executable(porefrac_dem_bench bench/dem_bench.cpp)
target_link_libraries(porefrac_dem_bench PRIVATE porefrac_dem_lib)

# A second solid solver: particles on a prescribed path (proves the solid role is swappable).
add_executable(porefrac_prescribed prescribed/prescribed_main.cpp)
target_link_libraries(porefrac_prescribed PRIVATE porefrac_dem_lib)
