# Campaign files, their validation, the run plan, run identity, the cost model and the
# compatibility of a campaign with a stored one. No MPI, no kernel runs: fast.
file(GLOB OROWAN_CAMPAIGN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(campaign_tests ${OROWAN_CAMPAIGN_TEST_SOURCES})
target_link_libraries(campaign_tests PRIVATE orowan_engine GTest::gtest_main)
# The shipped campaigns/ are tested as files.
target_compile_definitions(campaign_tests PRIVATE
                           OROWAN_CAMPAIGNS_DIR="${PROJECT_SOURCE_DIR}/campaigns"
                           OROWAN_CAMPAIGNS_DOC="${PROJECT_SOURCE_DIR}/docs/campaigns.md")
gtest_discover_tests(campaign_tests PROPERTIES LABELS campaign)
