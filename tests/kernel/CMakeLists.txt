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
  phase_timers_test)

foreach(test_name IN LISTS OROWAN_KERNEL_TESTS)
  add_executable(${test_name} ${test_name}.cpp)
  target_link_libraries(${test_name} PRIVATE orowan_kernel GTest::gtest_main)
  gtest_discover_tests(${test_name}
    PROPERTIES LABELS kernel
    DISCOVERY_TIMEOUT 60)
endforeach()
