# The serial DEM kernel: a library the engine, the tests and the benchmarks link.
add_library(orowan_kernel
  bicrystal.cpp
  dislocation_core.cpp
  energy_balance.cpp
  neighbor_list.cpp
  parameter_ranges.cpp
  scene.cpp
  simulation.cpp)
target_include_directories(orowan_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(orowan_kernel PUBLIC orowan_options spdlog::spdlog)
# FP operations cannot trap here (no FP exceptions are enabled), which lets GCC if-convert the
# branch-free contact laws into vector selects; without it the frictional pair loop stays
# scalar ("tree could trap"). It changes no result: the same IEEE operations are performed.
target_compile_options(orowan_kernel PRIVATE -fno-trapping-math)
