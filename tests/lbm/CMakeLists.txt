# Fluid solver tests: lattice, partially saturated cells, boundaries and flow validations.
add_executable(lbm_tests
  lattice_test.cpp
  psm_test.cpp
  channel_test.cpp
  porous_test.cpp
  polyhedron_test.cpp
  flow_channel_test.cpp
  coverage_test.cpp
  dormant_test.cpp
  fluid_scene_test.cpp
  open_channel_test.cpp
  pressure_load_test.cpp
  mass_balance_test.cpp)
target_link_libraries(lbm_tests PRIVATE porefrac_checks porefrac_lbm_lib GTest::gtest_main)
target_compile_definitions(lbm_tests PRIVATE PF_TEST_DATA="${PROJECT_SOURCE_DIR}/tests/data")
# Idle OpenMP threads must sleep, not spin: tests share two cores with other tests.
gtest_discover_tests(lbm_tests TEST_FILTER -*.Long*
                     PROPERTIES LABELS unit ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
gtest_discover_tests(lbm_tests TEST_FILTER *.Long*
                     PROPERTIES LABELS long ENVIRONMENT OMP_WAIT_POLICY=PASSIVE)
