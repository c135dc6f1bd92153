# Reducer tests (label `reduce`):
#  reduce_tests        the statistics, fits and collapse measure on constructed data (no MPI)
#  reduce_store_tests  a synthetic store written through the engine's Store (MPI singleton):
#                      steady values and errors of known AR(1) series, the table written back
#  reduce_figures_*    `orowan reduce` with the figure script on a synthetic campaign store;
#                      every expected figure file exists and is non-empty
add_executable(reduce_tests
  block_average_test.cpp
  collapse_test.cpp
  empirical_fit_test.cpp
  reduced_run_test.cpp
  steady_value_test.cpp)
target_link_libraries(reduce_tests PRIVATE orowan_reduce GTest::gtest_main)
gtest_discover_tests(reduce_tests PROPERTIES LABELS reduce DISCOVERY_TIMEOUT 60)

add_library(orowan_reduce_synthetic_store STATIC synthetic_store.cpp)
target_link_libraries(orowan_reduce_synthetic_store PUBLIC orowan_reduce)
# The C API only: Open MPI's deprecated C++ bindings, pulled in by <mpi.h> in C++, are not linked.
target_compile_definitions(orowan_reduce_synthetic_store PUBLIC OMPI_SKIP_MPICXX MPICH_SKIP_MPICXX)
# ... but the engine's objects include <mpi.h> without that definition and then need them.
find_package(MPI REQUIRED COMPONENTS CXX)
target_link_libraries(orowan_reduce_synthetic_store PUBLIC MPI::MPI_CXX)
add_executable(reduce_store_tests store_reduction_test.cpp mpi_test_main.cpp)
target_link_libraries(reduce_store_tests PRIVATE orowan_reduce_synthetic_store GTest::gtest)
gtest_discover_tests(reduce_store_tests PROPERTIES LABELS reduce DISCOVERY_TIMEOUT 60)

# The figure test: a synthetic campaign store -> `orowan reduce` (table, CSV, figures) -> every
# expected figure exists and is non-empty (check_figures.cmake).
add_executable(reduce_synthetic_campaign_store synthetic_campaign_store.cpp)
target_link_libraries(reduce_synthetic_campaign_store PRIVATE orowan_reduce_synthetic_store)
set(figure_store ${CMAKE_CURRENT_BINARY_DIR}/synthetic_figures.h5)
set(figure_directory ${CMAKE_CURRENT_BINARY_DIR}/synthetic_figures)
add_test(NAME reduce_figures_store
         COMMAND reduce_synthetic_campaign_store ${figure_store})
add_test(NAME reduce_figures_command
         COMMAND ${CMAKE_COMMAND} -E env OROWAN_PYTHON=${OROWAN_PYTHON}
                 $<TARGET_FILE:orowan> reduce ${figure_store} --figures ${figure_directory}
                 --csv ${CMAKE_CURRENT_BINARY_DIR}/synthetic_figures.csv)
add_test(NAME reduce_figures_exist
         COMMAND ${CMAKE_COMMAND} -DDIRECTORY=${figure_directory}
                 -DCSV=${CMAKE_CURRENT_BINARY_DIR}/synthetic_figures.csv
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.cmake)
set_tests_properties(reduce_figures_store PROPERTIES LABELS reduce FIXTURES_SETUP reduce_figure_store)
set_tests_properties(reduce_figures_command PROPERTIES LABELS reduce
                     FIXTURES_REQUIRED reduce_figure_store FIXTURES_SETUP reduce_figure_files)
set_tests_properties(reduce_figures_exist PROPERTIES LABELS reduce
                     FIXTURES_REQUIRED reduce_figure_files)
