# The serial DEM kernel: a library the engine, the tests and the benchmarks link.
add_library(orowan_kernel
  bicrystal.cpp
  neighbor_list.cpp
  scene.cpp
  simulation.cpp)
target_include_directories(orowan_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(orowan_kernel PUBLIC orowan_options spdlog::spdlog)
