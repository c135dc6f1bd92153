# Numerically hard cases (label `hard`), shortened to run in a few minutes in Release:
# the energy balance of the largest, fastest system and of the stiffest, most damped and most
# frictional contacts; the time-step bound; the long-run drift of the wall and the wrapping;
# the spin bounds of both integrations of the tangential damping in shear.
# (The run forced past stability is tests/engine/campaign_refusals_test.sh, also `hard`.)
set(OROWAN_HARD_TESTS
  energy_balance_test
  largest_system_test
  time_step_bound_test
  long_run_drift_test
  damping_bound_test)

foreach(test_name IN LISTS OROWAN_HARD_TESTS)
  add_executable(${test_name} ${test_name}.cpp)
  target_link_libraries(${test_name} PRIVATE orowan_kernel GTest::gtest_main)
  gtest_discover_tests(${test_name}
    PROPERTIES LABELS hard TIMEOUT 300
    DISCOVERY_TIMEOUT 60)
endforeach()
