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
  phase_timers_test)

foreach(test_name IN LISTS OROWAN_KERNEL_TESTS)
  add_executable(${test_name} ${test_name}.cpp)
  target_link_libraries(${test_name} PRIVATE orowan_kernel GTest::gtest_main)
  gtest_discover_tests(${test_name}
    PROPERTIES LABELS kernel
    DISCOVERY_TIMEOUT 60)
endforeach()
target_compile_definitions(parameter_ranges_test PRIVATE
  OROWAN_CAMPAIGNS_DOC="${PROJECT_SOURCE_DIR}/docs/campaigns.md")

# The command line refuses what the kernel refuses (the ends of alpha's open interval), with
# the table's words, before any simulation starts.
add_test(NAME cli_simulate_refuses_alpha_at_open_end
         COMMAND orowan simulate --alpha 0.5 --relaxation-steps 1 --shear-steps 1)
set_tests_properties(cli_simulate_refuses_alpha_at_open_end PROPERTIES LABELS kernel
                     PASS_REGULAR_EXPRESSION "must be in \\(0, 0.5\\)")
