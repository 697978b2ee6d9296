# DEM tests (issue: spheropolyhedra, contact and bond laws, rigid-body integration).
add_executable(dem_tests
  shapes_test.cpp
  integrator_test.cpp
  collision_test.cpp
  polyhedron_contact_test.cpp
  contact_reference_test.cpp
  bonds_test.cpp
  weibull_test.cpp
  bad_input_test.cpp
  determinism_test.cpp
  solid_scene_test.cpp)
target_link_libraries(dem_tests PRIVATE porefrac_dem_lib GTest::gtest_main)
target_compile_definitions(dem_tests PRIVATE PF_SCENES="${PROJECT_SOURCE_DIR}/launch/scenes")
gtest_discover_tests(dem_tests PROPERTIES LABELS unit)

# The sample generator (dem_solver/sample/); ctest -R sample runs these.
add_executable(dem_sample_tests sample_test.cpp)
target_link_libraries(dem_sample_tests PRIVATE porefrac_dem_lib GTest::gtest_main)
gtest_discover_tests(dem_sample_tests TEST_PREFIX "sample." PROPERTIES LABELS unit)
