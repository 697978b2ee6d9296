cmake_minimum_required(VERSION 3.20)
project(porefrac LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)
find_library(LCM_LIBRARY lcm REQUIRED)
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp REQUIRED)
find_program(LCM_GEN lcm-gen REQUIRED)

# Before the solvers: CGAL's package (dem_solver) declares BUILD_TESTING off when it is first.
include(CTest)

add_subdirectory(messages)
add_subdirectory(coupler)
add_subdirectory(dem_solver)
add_subdirectory(lbm_solver)
add_subdirectory(checks)

if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
