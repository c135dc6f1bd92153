# Statistics shared by the engine (adaptive stopping) and the reducer: block averaging, steady
# values, the bulk friction estimator and weighted linear least squares. Depends on nothing of
# orowan.
add_library(orowan_stats block_average.cpp steady_value.cpp bulk_friction.cpp
                         linear_least_squares.cpp)
target_include_directories(orowan_stats PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(orowan_stats PUBLIC Eigen3::Eigen PRIVATE orowan_options)
