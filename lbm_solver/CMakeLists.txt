add_library(porefrac_lbm_lib
  grid.cpp
  boundary.cpp
  polyhedron.cpp
  coverage.cpp
  dormant.cpp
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
# The triad's loop is a few instructions: where the linker happens to place it decided 20 % of
# its bandwidth (28 against 34 GB/s, the same code 32 bytes apart). Aligned, it does not.
set_source_files_properties(bench/lbm_bench.cpp PROPERTIES COMPILE_OPTIONS -falign-loops=64)

# A second fluid solver: analytic Stokes drag, no lattice (proves the fluid role is swappable).
add_executable(porefrac_stokes stokes/stokes_main.cpp)
target_link_libraries(porefrac_stokes PRIVATE porefrac_transport porefrac_run)
