find_package(GTest REQUIRED)
include(GoogleTest)

# Helpers shared by the test folders (scene texts).
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

add_executable(unit_tests
  unit/run_scene_test.cpp
  unit/process_options_test.cpp
  unit/message_test.cpp
  unit/state_file_test.cpp)
target_link_libraries(unit_tests PRIVATE porefrac_run porefrac_transport GTest::gtest_main)
gtest_discover_tests(unit_tests PROPERTIES LABELS unit)

# The endpoint tests use a real LCM bus, so they run inside a private network namespace.
add_executable(endpoint_tests unit/endpoint_test.cpp)
target_link_libraries(endpoint_tests PRIVATE porefrac_transport GTest::gtest_main Threads::Threads)
add_test(NAME endpoint COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh $<TARGET_FILE:endpoint_tests>)
set_tests_properties(endpoint PROPERTIES LABELS unit TIMEOUT 60)
# Hostile datagrams on every channel of a small fake run, on a real bus in a private namespace.
add_executable(fuzz_tests unit/fuzz_test.cpp)
target_link_libraries(fuzz_tests PRIVATE porefrac_transport GTest::gtest_main Threads::Threads)
add_test(NAME endpoint_fuzz COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/in_netns.sh $<TARGET_FILE:fuzz_tests>)
set_tests_properties(endpoint_fuzz PROPERTIES LABELS unit TIMEOUT 60)
# The same end to end: a real run of a scene, clean and flooded by a hostile publisher.
add_executable(pf_hostile_publisher unit/hostile_publisher.cpp)
target_link_libraries(pf_hostile_publisher PRIVATE porefrac_transport)
add_test(NAME hostile_run
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/unit/hostile_run.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} $<TARGET_FILE:pf_hostile_publisher>
                 ${CMAKE_CURRENT_SOURCE_DIR}/scenes/small_sphere.toml
                 ${PROJECT_BINARY_DIR}/test_runs/hostile_run)
set_tests_properties(hostile_run PROPERTIES LABELS integration TIMEOUT 120)

add_executable(integration_tests integration/run_helpers.cpp integration/run_test.cpp
               integration/hydrofrac_test.cpp integration/channel_network_test.cpp
               integration/hydrofrac_physics_test.cpp
               integration/swap_test.cpp)
target_link_libraries(integration_tests PRIVATE porefrac_checks porefrac_lbm_lib porefrac_dem_lib
                      GTest::gtest_main)
target_compile_definitions(integration_tests PRIVATE PF_ROOT="${PROJECT_SOURCE_DIR}"
                           PF_BUILD="${PROJECT_BINARY_DIR}")
gtest_discover_tests(integration_tests PROPERTIES LABELS integration TIMEOUT 180)

add_subdirectory(dem)
add_subdirectory(lbm)
add_subdirectory(coupled)
add_subdirectory(coupler)

# The analysis tools in launch/ (fracture summary, hydrofracturing plots) on synthetic runs.
add_test(NAME fracture_summary
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/launch/test_fracture_summary.py)
set_tests_properties(fracture_summary PROPERTIES LABELS unit TIMEOUT 60)
add_test(NAME fracture_tree
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/launch/test_fracture_tree.py)
set_tests_properties(fracture_tree PROPERTIES LABELS unit TIMEOUT 60)
# The parameter study: TOML emitter, overrides, report on a synthetic study, dry run.
add_test(NAME study COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/launch/test_study.py)
set_tests_properties(study PROPERTIES LABELS unit TIMEOUT 120)
# The quick study itself (10 reduced runs, about 2 minutes on 2 cores), and its resume.
add_test(NAME study_quick
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/launch/study_quick.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/test_runs/study_quick)
set_tests_properties(study_quick PROPERTIES LABELS integration TIMEOUT 900)
# The hard-case suite: scenes under tests/scenes/hard/ that must stay bounded or be refused.
add_test(NAME hard_cases COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hard/run_hard.py
                                 ${PROJECT_BINARY_DIR}/test_runs/hard)
set_tests_properties(hard_cases PROPERTIES LABELS integration TIMEOUT 600
                     ENVIRONMENT PF_BUILD=${PROJECT_BINARY_DIR})
# A rerun into an earlier run's folder keeps the user's files.
add_test(NAME rerun_keeps_user_files
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/launch/rerun_keeps_user_files.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/test_runs/rerun_keeps_user_files)
set_tests_properties(rerun_keeps_user_files PROPERTIES LABELS integration TIMEOUT 120)
# A full disk stops the run with the file and the reason named, and keeps what was written whole.
add_test(NAME disk_full
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/launch/disk_full.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/test_runs/disk_full)
set_tests_properties(disk_full PROPERTIES LABELS integration TIMEOUT 120)
# The fluid inside a particle, corrected, against Stokes' oscillating sphere.
add_test(NAME interior_fluid_added_mass
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/launch/added_mass.py
                 ${PROJECT_BINARY_DIR}/test_runs/added_mass)
set_tests_properties(interior_fluid_added_mass PROPERTIES LABELS integration TIMEOUT 240
                     ENVIRONMENT PF_BUILD=${PROJECT_BINARY_DIR})
# The rotary analogue: a sphere turning back and forth, its torque against the unsteady Stokes
# solution, with and without the interior-fluid correction (about 15 s).
add_test(NAME interior_fluid_rotational_inertia
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/launch/rotational_inertia.py
                 ${PROJECT_BINARY_DIR}/test_runs/rotational_inertia)
set_tests_properties(interior_fluid_rotational_inertia PROPERTIES LABELS integration TIMEOUT 240
                     ENVIRONMENT PF_BUILD=${PROJECT_BINARY_DIR})
# The start of a settling sphere against the Basset-Boussinesq-Oseen equation, with and without
# the interior-fluid correction (about 20 s).
add_test(NAME settling_start_bbo
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/launch/settling_start.py
                 ${PROJECT_BINARY_DIR}/test_runs/settling_start)
set_tests_properties(settling_start_bbo PROPERTIES LABELS integration TIMEOUT 300
                     ENVIRONMENT PF_BUILD=${PROJECT_BINARY_DIR})
# A sphere settling in a box of oil against ten Cate et al.'s (2002) measured speeds, all four
# oils at d = 9 cells (about 1.5 minutes on 2 cores).
add_test(NAME ten_cate_settling_sphere
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/launch/ten_cate.py
                 ${PROJECT_BINARY_DIR}/test_runs/ten_cate --no-build --tolerance 0.05)
set_tests_properties(ten_cate_settling_sphere PROPERTIES LABELS integration TIMEOUT 600
                     ENVIRONMENT PF_BUILD=${PROJECT_BINARY_DIR})
# A run killed with SIGKILL resumes from its checkpoint to byte-identical output; checkpoints of
# another scene or build are refused.
add_test(NAME resume_after_kill
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/launch/resume.sh ${PROJECT_SOURCE_DIR}
                 ${PROJECT_BINARY_DIR} ${PROJECT_BINARY_DIR}/test_runs/resume_after_kill)
set_tests_properties(resume_after_kill PROPERTIES LABELS integration TIMEOUT 240)
