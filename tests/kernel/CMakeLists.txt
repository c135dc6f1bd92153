# Physics tests of the serial DEM kernel: one executable per concept, each test labelled
# `kernel`. Each file states its reference (closed form, independent integration, conservation
# law) and tolerance at its top.
set(OROWAN_KERNEL_TESTS
  static_overlap_test
  contact_law_test
  collision_test
  oblique_collision_test
  energy_conservation_test
  bicrystal_geometry_test
  stress_test
  dislocation_test
  validation_test
  fast_path_test
  checkpoint_restore_test
  spin_stability_test
  dislocation_core_test
  parameter_ranges_test
  phase_timers_test
  kernel_path_test)

foreach(test_name IN LISTS OROWAN_KERNEL_TESTS)
  add_executable(${test_name} ${test_name}.cpp)
  target_link_libraries(${test_name} PRIVATE orowan_kernel GTest::gtest_main)
  gtest_discover_tests(${test_name}
    PROPERTIES LABELS kernel
    DISCOVERY_TIMEOUT 60)
endforeach()
# kernel_path_test compiles the pair loop itself as the reference of a baseline-only build:
# with the kernel's own flags (kernel/CMakeLists.txt).
target_compile_options(kernel_path_test PRIVATE -fno-trapping-math)
target_compile_definitions(parameter_ranges_test PRIVATE
  OROWAN_CAMPAIGNS_DOC="${PROJECT_SOURCE_DIR}/docs/campaigns.md")

# The command line refuses what the kernel refuses (the ends of alpha's open interval), with
# the table's words, before any simulation starts.
add_test(NAME cli_simulate_refuses_alpha_at_open_end
         COMMAND orowan simulate --alpha 0.5 --relaxation-steps 1 --shear-steps 1)
set_tests_properties(cli_simulate_refuses_alpha_at_open_end PROPERTIES LABELS kernel
                     PASS_REGULAR_EXPRESSION "must be in \\(0, 0.5\\)")

# The kernel paths (kernel/kernel_path.hpp). The objects of the hot loops keep their symbols in
# their own namespaces, so that no AVX-512 code can be reached without the CPU check:
set(OROWAN_KERNEL_LOOP_OBJECTS baseline=$<TARGET_OBJECTS:orowan_kernel_loops_baseline>)
if(OROWAN_AVX512_PATH)
  list(APPEND OROWAN_KERNEL_LOOP_OBJECTS avx512=$<TARGET_OBJECTS:orowan_kernel_loops_avx512>)
endif()
add_test(NAME kernel_loop_symbols_stay_in_their_namespace
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/kernel_loop_symbols_test.sh
                 ${OROWAN_KERNEL_LOOP_OBJECTS})
set_tests_properties(kernel_loop_symbols_stay_in_their_namespace PROPERTIES LABELS kernel
                     PASS_REGULAR_EXPRESSION "PASS")
# `orowan --version` names the path that runs; a path that cannot run is refused before any
# work, naming the variable; an unknown one lists the choices.
add_test(NAME cli_version_names_the_forced_kernel_path COMMAND orowan --version)
set_tests_properties(cli_version_names_the_forced_kernel_path PROPERTIES LABELS kernel
  ENVIRONMENT OROWAN_KERNEL_PATH=${OROWAN_ARCH}
  PASS_REGULAR_EXPRESSION "kernel path ${OROWAN_ARCH} \\(OROWAN_KERNEL_PATH=${OROWAN_ARCH}; built: ")
add_test(NAME cli_unknown_kernel_path_is_refused
         COMMAND orowan simulate --relaxation-steps 1 --shear-steps 1)
set_tests_properties(cli_unknown_kernel_path_is_refused PROPERTIES LABELS kernel
  ENVIRONMENT OROWAN_KERNEL_PATH=v5
  PASS_REGULAR_EXPRESSION "OROWAN_KERNEL_PATH=v5 names no kernel path: use auto or one of")
# Under an emulated CPU without AVX-512 (qemu-user's Haswell: AVX2, FMA, no AVX-512) the binary
# takes the baseline path, runs a small simulation, and refuses a forced x86-64-v4; an AVX-512
# instruction there would stop it with SIGILL. Skipped where qemu-x86_64 is not installed.
find_program(OROWAN_QEMU_X86_64 qemu-x86_64)
add_test(NAME kernel_runs_on_a_cpu_without_avx512
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cpu_without_avx512_test.sh $<TARGET_FILE:orowan>
                 "${OROWAN_QEMU_X86_64}")
set_tests_properties(kernel_runs_on_a_cpu_without_avx512 PROPERTIES LABELS kernel
                     SKIP_RETURN_CODE 77 TIMEOUT 300)
