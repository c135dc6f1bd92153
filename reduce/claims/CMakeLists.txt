# The claims tool: a study's claims (a YAML claims file) evaluated on reduced tables, with a
# verdict per claim (docs/reduce.md, "Claims"). Above the reducer: it reads its tables and uses
# its fits and collapse measure, so that each formula stays in one place.
file(GLOB OROWAN_CLAIMS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(orowan_claims ${OROWAN_CLAIMS_SOURCES})
target_link_libraries(orowan_claims PUBLIC orowan_reduce yaml-cpp fmt::fmt)
