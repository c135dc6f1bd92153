# The arithmetic of the speed-against-error report (bench/accuracy_*.hpp), label `accuracy`:
# deviations in units of the combined error, the run-length study and its power-law fit on
# AR(1) series with a known error, and the step budget. No simulation is run (the report
# itself is a benchmark: bench/accuracy.md).
add_executable(accuracy_tests accuracy_statistics_test.cpp accuracy_plan_test.cpp)
target_link_libraries(accuracy_tests PRIVATE orowan_reduce orowan_engine GTest::gtest_main)
gtest_discover_tests(accuracy_tests PROPERTIES LABELS accuracy DISCOVERY_TIMEOUT 60)
