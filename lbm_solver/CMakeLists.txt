add_library(porefrac_lbm_lib
  grid.cpp
  boundary.cpp
  polyhedron.cpp
  coverage.cpp
  collide_stream.cpp
  fields.cpp
  interior_inertia.cpp
  lbm_model.cpp
  cell_area.cpp
  flow_channels.cpp
  particle_map.cpp
  probes.cpp
  fluid_run.cpp
  scene/fluid_spec.cpp
  scene/pressure_bounds.cpp
  scene/fluid_boundaries.cpp
  scene/fluid_scene.cpp)
# The vector kernels are compiled for AVX-512 / AVX2, which bring FMA: keep a * b + c rounded
# twice, as in the scalar code, so every instruction set gives the same bits.
set_source_files_properties(collide_stream.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_include_directories(porefrac_lbm_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(porefrac_lbm_lib PUBLIC porefrac_transport porefrac_run
                      OpenMP::OpenMP_CXX)

add_executable(porefrac_lbm main.cpp)
target_link_libraries(porefrac_lbm PRIVATE porefrac_lbm_lib)

# Speed against memory bandwidth: run by launch/bench.sh, not by the tests.
add_executable(lbm_bench bench/lbm_bench.cpp)
target_link_libraries(lbm_bench PRIVATE porefrac_lbm_lib)

# A second fluid solver: analytic Stokes drag, no lattice (proves the fluid role is swappable).
add_executable(porefrac_stokes stokes/stokes_main.cpp)
target_link_libraries(porefrac_stokes PRIVATE porefrac_transport porefrac_run)
