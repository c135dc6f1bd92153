# Small operating-system helpers (running a child program). Depends on nothing of orowan.
add_library(orowan_support child_process.cpp)
target_include_directories(orowan_support PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(orowan_support PRIVATE orowan_options)
