# LCM types are turned into C++ headers at build time; nothing generated is committed.
file(GLOB LCM_TYPES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(GEN_HEADERS "")
foreach(type_file ${LCM_TYPES})
  get_filename_component(type_name ${type_file} NAME_WE)
  list(APPEND GEN_HEADERS ${GEN_DIR}/porefrac/${type_name}.hpp)
endforeach()
add_custom_command(
  OUTPUT ${GEN_HEADERS}
  COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${GEN_DIR} ${LCM_TYPES}
  DEPENDS ${LCM_TYPES}
  COMMENT "lcm-gen: porefrac message types")
add_custom_target(porefrac_lcm_types DEPENDS ${GEN_HEADERS})

# The shared run layer every process links: strict scene reading, [run] and [domain], units,
# the process lifecycle and the HDF5/XDMF writers. It depends on nothing else in porefrac.
add_library(porefrac_run
  run/toml_reader.cpp
  run/run_scene.cpp
  run/process_options.cpp
  run/h5_series.cpp
  run/state_file.cpp
  run/xdmf.cpp)
target_include_directories(porefrac_run PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(porefrac_run PUBLIC tomlplusplus::tomlplusplus HDF5::HDF5)

add_library(porefrac_transport
  transport/endpoint.cpp
  transport/validate.cpp
  transport/fault_injection.cpp
  transport/process_endpoint.cpp
  transport/solver_session.cpp
  transport/heartbeat.cpp)
add_dependencies(porefrac_transport porefrac_lcm_types)
target_include_directories(porefrac_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Generated and third-party headers: not ours to warn about.
target_include_directories(porefrac_transport SYSTEM PUBLIC ${GEN_DIR} ${LCM_INCLUDE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(porefrac_transport PUBLIC porefrac_run ${LCM_LIBRARY} Threads::Threads)
