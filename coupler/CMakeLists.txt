add_library(porefrac_coupler_lib clock.cpp checkpoint.cpp failure_log.cpp summary.cpp
  liveness.cpp)
target_include_directories(porefrac_coupler_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(porefrac_coupler_lib PUBLIC porefrac_transport porefrac_run HDF5::HDF5)

add_executable(porefrac_coupler main.cpp)
target_link_libraries(porefrac_coupler PRIVATE porefrac_coupler_lib)

add_executable(porefrac_replay replay_main.cpp replay.cpp)
target_link_libraries(porefrac_replay PRIVATE porefrac_transport)
