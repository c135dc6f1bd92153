# The shared statistics (label `stats`; they were part of the reducer's suite and keep its label
# too): block-averaged errors against the exact standard error of AR(1) series, steady windows.
add_executable(stats_tests block_average_test.cpp steady_value_test.cpp)
target_link_libraries(stats_tests PRIVATE orowan_stats GTest::gtest_main)
gtest_discover_tests(stats_tests PROPERTIES LABELS "stats;reduce" DISCOVERY_TIMEOUT 60)
