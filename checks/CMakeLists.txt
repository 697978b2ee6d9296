# Flow checks with references of their own (the cubic law of an open channel, the Kirchhoff
# network of an intact sample): shared by the tests and the accuracy sweep.
add_library(porefrac_checks channel_flux.cpp channel_network.cpp)
target_include_directories(porefrac_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(porefrac_checks PUBLIC porefrac_lbm_lib porefrac_dem_lib)

# The channels' accuracy against resolution, collision and tau: run by launch/accuracy_cost.sh.
add_executable(porefrac_channel_accuracy channel_accuracy.cpp)
target_link_libraries(porefrac_channel_accuracy PRIVATE porefrac_checks)
