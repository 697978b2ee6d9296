# Coupled LBM-DEM validations (sedimentation benchmarks). Real runs through launch/run.sh;
# the *.Long* tests run the fine scenes (launch/test.sh -L long).
add_executable(coupled_tests
  ../integration/run_helpers.cpp
  track.cpp
  strack_cook_test.cpp
  dkt_test.cpp)
target_link_libraries(coupled_tests PRIVATE porefrac_run GTest::gtest_main)
target_include_directories(coupled_tests PRIVATE ../integration)
target_compile_definitions(coupled_tests PRIVATE PF_ROOT="${PROJECT_SOURCE_DIR}"
                           PF_BUILD="${PROJECT_BINARY_DIR}")
gtest_discover_tests(coupled_tests TEST_FILTER -*.Long*
                     PROPERTIES LABELS integration TIMEOUT 900)
gtest_discover_tests(coupled_tests TEST_FILTER *.Long*
                     PROPERTIES LABELS long TIMEOUT 3600)
