# Reducer tests (label `reduce`):
#  reduce_tests        the statistics, fits and collapse measure on constructed data (no MPI)
#  reduce_claims_tests the claims tool on constructed tables
#  reduce_store_tests  a synthetic store written through the engine's Store (MPI singleton):
#                      steady values and errors of known AR(1) series, the table written back
#  reduce_figures_*    `orowan reduce` with the figure script on a synthetic campaign store;
#                      every expected figure file exists and is non-empty
add_executable(reduce_tests
  collapse_test.cpp
  empirical_fit_test.cpp
  reduced_run_test.cpp)
target_link_libraries(reduce_tests PRIVATE orowan_reduce GTest::gtest_main)
gtest_discover_tests(reduce_tests PROPERTIES LABELS reduce DISCOVERY_TIMEOUT 60)

# The claims tool on constructed tables (closed-form answers) and its refusals.
add_executable(reduce_claims_tests claims_test.cpp)
target_link_libraries(reduce_claims_tests PRIVATE orowan_claims GTest::gtest_main)
gtest_discover_tests(reduce_claims_tests PROPERTIES LABELS reduce DISCOVERY_TIMEOUT 60)

# The verdict and the measured dislocation on short real shear runs of the kernel.
add_executable(reduce_sheared_crystal_tests validity_test.cpp dislocation_glide_test.cpp)
target_link_libraries(reduce_sheared_crystal_tests PRIVATE orowan_reduce orowan_engine GTest::gtest_main)
target_include_directories(reduce_sheared_crystal_tests PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(reduce_sheared_crystal_tests PROPERTIES LABELS reduce DISCOVERY_TIMEOUT 60)

add_library(orowan_reduce_synthetic_store STATIC synthetic_store.cpp)
target_link_libraries(orowan_reduce_synthetic_store PUBLIC orowan_reduce orowan_engine)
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

# The claims tool reads a store's /results/reduced and its CSV into the same verdicts; and on
# the committed slice table its fits and ranges equal numpy's and pandas'.
add_test(NAME reduce_claims_store_and_csv
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/claims_store_and_csv_test.sh $<TARGET_FILE:orowan>
                 ${PROJECT_SOURCE_DIR}/campaigns/paper.claims.yaml ${figure_store}
                 ${CMAKE_CURRENT_BINARY_DIR}/synthetic_figures.csv)
set_tests_properties(reduce_claims_store_and_csv PROPERTIES LABELS reduce
                     FIXTURES_REQUIRED reduce_figure_files)
add_test(NAME reduce_claims_reference
         COMMAND ${OROWAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/claims_reference_test.py
                 $<TARGET_FILE:orowan> ${PROJECT_SOURCE_DIR}/campaigns/paper.claims.yaml
                 ${PROJECT_SOURCE_DIR}/bench/results/paper-slice/paper-slice.reduced.csv)
set_tests_properties(reduce_claims_reference PROPERTIES LABELS reduce)

# The same with every shear run failed: reduce says so, the table is empty, and every figure
# but the configuration (drawn from a relaxed state) says "no data" in its panels instead of
# drawing empty frames.
set(empty_store ${CMAKE_CURRENT_BINARY_DIR}/synthetic_all_failed.h5)
set(empty_directory ${CMAKE_CURRENT_BINARY_DIR}/synthetic_all_failed_figures)
add_test(NAME reduce_empty_figures_store
         COMMAND reduce_synthetic_campaign_store ${empty_store} --all-failed)
add_test(NAME reduce_empty_figures_command
         COMMAND ${CMAKE_COMMAND} -E env OROWAN_PYTHON=${OROWAN_PYTHON}
                 $<TARGET_FILE:orowan> reduce ${empty_store} --figures ${empty_directory}
                 --csv ${CMAKE_CURRENT_BINARY_DIR}/synthetic_all_failed.csv)
set_tests_properties(reduce_empty_figures_store PROPERTIES LABELS reduce
                     FIXTURES_SETUP reduce_empty_store)
add_test(NAME reduce_empty_figures_exist
         COMMAND ${CMAKE_COMMAND} -DDIRECTORY=${empty_directory} -DEMPTY_TABLE=ON
                 -DCSV=${CMAKE_CURRENT_BINARY_DIR}/synthetic_all_failed.csv
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.cmake)
set_tests_properties(reduce_empty_figures_exist PROPERTIES LABELS reduce
                     FIXTURES_REQUIRED reduce_empty_files)
set_tests_properties(reduce_empty_figures_command PROPERTIES LABELS reduce
  FIXTURES_REQUIRED reduce_empty_store FIXTURES_SETUP reduce_empty_files
  PASS_REGULAR_EXPRESSION "no shear run has finished, so the table is empty.*friction_and_damping: 3 panel\\(s\\) without data.*empirical_fit: 2 panel\\(s\\) without data")

# The demo campaign (campaigns/demo.yaml, ~3 core-minutes) run into the build directory, or the
# store of scripts/demo when CMake is given one (-DOROWAN_REDUCE_DEMO_STORE=out/demo.h5); then
# reduced on a copy (as scripts/demo does: the second half of each series), every figure present.
set(OROWAN_REDUCE_DEMO_STORE "" CACHE FILEPATH "demo store whose reduction and figures CTest checks")
set(demo_copy ${CMAKE_CURRENT_BINARY_DIR}/demo_copy.h5)
set(demo_directory ${CMAKE_CURRENT_BINARY_DIR}/demo_figures)
if(OROWAN_REDUCE_DEMO_STORE)
  add_test(NAME reduce_demo_copy
           COMMAND ${CMAKE_COMMAND} -E copy ${OROWAN_REDUCE_DEMO_STORE} ${demo_copy})
else()
  set(demo_store ${CMAKE_CURRENT_BINARY_DIR}/demo.h5)
  string(REPLACE ";" " " demo_mpiexec_flags "${OROWAN_MPIEXEC_FLAGS}")
  add_test(NAME reduce_demo_campaign
           COMMAND ${CMAKE_COMMAND} -DOROWAN=$<TARGET_FILE:orowan> -DMPIEXEC=${MPIEXEC_EXECUTABLE}
                   "-DMPIEXEC_FLAGS=${demo_mpiexec_flags}"
                   -DCAMPAIGN=${PROJECT_SOURCE_DIR}/campaigns/demo.yaml -DSTORE=${demo_store}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_demo_campaign.cmake)
  set_tests_properties(reduce_demo_campaign PROPERTIES LABELS "reduce;demo" TIMEOUT 1500
                       RUN_SERIAL TRUE FIXTURES_SETUP reduce_demo_run)
  add_test(NAME reduce_demo_copy COMMAND ${CMAKE_COMMAND} -E copy ${demo_store} ${demo_copy})
  set_tests_properties(reduce_demo_copy PROPERTIES FIXTURES_REQUIRED reduce_demo_run)
endif()
add_test(NAME reduce_demo_command
         COMMAND ${CMAKE_COMMAND} -E env OROWAN_PYTHON=${OROWAN_PYTHON}
                 $<TARGET_FILE:orowan> reduce ${demo_copy} --window 0.5 --figures ${demo_directory}
                 --csv ${CMAKE_CURRENT_BINARY_DIR}/demo_copy.csv)
add_test(NAME reduce_demo_figures_exist
         COMMAND ${CMAKE_COMMAND} -DDIRECTORY=${demo_directory}
                 -DCSV=${CMAKE_CURRENT_BINARY_DIR}/demo_copy.csv
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.cmake)
set_tests_properties(reduce_demo_copy PROPERTIES LABELS reduce FIXTURES_SETUP reduce_demo_store)
set_tests_properties(reduce_demo_command PROPERTIES LABELS reduce
                     FIXTURES_REQUIRED reduce_demo_store FIXTURES_SETUP reduce_demo_files)
set_tests_properties(reduce_demo_figures_exist PROPERTIES LABELS reduce
                     FIXTURES_REQUIRED reduce_demo_files)

# docs/reduce.md holds exactly the column list generated from reduce/reduced_columns.cpp
# (`reduced_columns_doc --write docs/reduce.md` updates it), as docs/store.md the schema's.
add_executable(reduced_columns_doc reduced_columns_doc.cpp)
target_link_libraries(reduced_columns_doc PRIVATE orowan_reduce)
target_include_directories(reduced_columns_doc PRIVATE ${PROJECT_SOURCE_DIR})
add_test(NAME reduced_columns_doc_current
         COMMAND reduced_columns_doc --check ${PROJECT_SOURCE_DIR}/docs/reduce.md)
set_tests_properties(reduced_columns_doc_current PROPERTIES LABELS "reduce;docs")
