# Unit tests of the coupler (failure log, lock-step clock) and of the shared XDMF writer.
add_library(coupler_test_support STATIC h5_read.cpp mini_xml.cpp)
target_link_libraries(coupler_test_support PUBLIC HDF5::HDF5 GTest::gtest)

add_executable(coupler_tests failure_log_test.cpp xdmf_test.cpp)
target_link_libraries(coupler_tests PRIVATE porefrac_coupler_lib coupler_test_support
                      GTest::gtest_main)
gtest_discover_tests(coupler_tests PROPERTIES LABELS unit)

# The clock talks to fake solvers over a real LCM bus: a private network namespace, as for
# the endpoint tests.
add_executable(coupler_clock_tests clock_test.cpp fake_solver.cpp)
target_link_libraries(coupler_clock_tests PRIVATE porefrac_coupler_lib coupler_test_support
                      GTest::gtest_main Threads::Threads)
add_test(NAME coupler_clock
         COMMAND ${PROJECT_SOURCE_DIR}/tests/in_netns.sh $<TARGET_FILE:coupler_clock_tests>)
set_tests_properties(coupler_clock PROPERTIES LABELS unit TIMEOUT 60)
