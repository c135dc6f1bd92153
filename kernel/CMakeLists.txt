# The serial DEM kernel: a library the engine, the tests and the benchmarks link.
add_library(orowan_kernel
  bicrystal.cpp
  dislocation_core.cpp
  energy_balance.cpp
  kernel_path.cpp
  neighbor_list.cpp
  pair_buffers.cpp
  pair_search.cpp
  parameter_ranges.cpp
  scene.cpp
  simulation.cpp)
target_include_directories(orowan_kernel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(orowan_kernel PUBLIC orowan_options spdlog::spdlog)
# FP operations cannot trap here (no FP exceptions are enabled), which lets GCC if-convert the
# branch-free contact laws into vector selects; without it the frictional pair loop stays
# scalar ("tree could trap"). It changes no result: the same IEEE operations are performed.
target_compile_options(orowan_kernel PRIVATE -fno-trapping-math)

# The hot loops (kernel_loops.cpp: pair forces, force sums, kick and drift), compiled once per
# instruction-set level into its own object, in its own namespace (isa_namespace.hpp), so that
# no symbol of one level can stand in for the other's at link time. kernel_path.cpp picks one
# at start-up. `orowan_kernel_loops_<isa>` MARCH: the -march of that level.
function(orowan_add_kernel_loops isa march)
  add_library(orowan_kernel_loops_${isa} OBJECT kernel_loops.cpp)
  target_include_directories(orowan_kernel_loops_${isa} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(orowan_kernel_loops_${isa} PRIVATE orowan_common_options)
  target_compile_options(orowan_kernel_loops_${isa} PRIVATE -march=${march} -fno-trapping-math)
  target_compile_definitions(orowan_kernel_loops_${isa} PRIVATE OROWAN_KERNEL_ISA=${isa})
  target_sources(orowan_kernel PRIVATE $<TARGET_OBJECTS:orowan_kernel_loops_${isa}>)
endfunction()
orowan_add_kernel_loops(baseline ${OROWAN_ARCH})
target_compile_definitions(orowan_kernel PRIVATE OROWAN_BASELINE_ARCH="${OROWAN_ARCH}")
if(OROWAN_AVX512_PATH)
  orowan_add_kernel_loops(avx512 x86-64-v4)
  target_compile_definitions(orowan_kernel PRIVATE OROWAN_HAS_AVX512_PATH=1)
endif()
