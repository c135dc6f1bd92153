# Python tests (label `python`): the store's labels and dimension scales, the orowan Python
# reader (python/orowan), its figures module (orowan.figures) and `orowan export`, on a real
# store of the tiny campaign made by the fixture python_tiny_store (mpirun, 2 ranks, then
# `orowan reduce`); snapshots on a store of snapshots.yaml made by the fixture
# python_snapshot_store. Run by /usr/bin/python3 with h5py, pandas, xarray, matplotlib and ASE
# (scripts/setup installs them).
set(python_store_directory ${CMAKE_CURRENT_BINARY_DIR}/tiny_store)
set(python_store ${python_store_directory}/tiny.h5)
string(REPLACE ";" " " python_mpiexec_flags "${OROWAN_MPIEXEC_FLAGS}")
add_test(NAME python_tiny_store
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_tiny_store.sh $<TARGET_FILE:orowan>
                 ${MPIEXEC_EXECUTABLE} "${python_mpiexec_flags}"
                 ${PROJECT_SOURCE_DIR}/campaigns/tiny.yaml ${python_store_directory})
set_tests_properties(python_tiny_store PROPERTIES LABELS "python;reduce" TIMEOUT 600
                     FIXTURES_SETUP python_tiny_store)

# A store with snapshots (tests/python/snapshots.yaml), for test_snapshots.py.
set(python_snapshot_store_directory ${CMAKE_CURRENT_BINARY_DIR}/snapshot_store)
add_test(NAME python_snapshot_store
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/make_snapshot_store.sh $<TARGET_FILE:orowan>
                 ${MPIEXEC_EXECUTABLE} "${python_mpiexec_flags}"
                 ${CMAKE_CURRENT_SOURCE_DIR}/snapshots.yaml ${python_snapshot_store_directory})
set_tests_properties(python_snapshot_store PROPERTIES LABELS "python" TIMEOUT 600
                     FIXTURES_SETUP python_snapshot_store)
add_test(NAME python_snapshots
         COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/python
                 OROWAN_TEST_SNAPSHOT_STORE=${python_snapshot_store_directory}/tiny_snapshots.h5
                 OROWAN_TEST_SNAPSHOT_CAMPAIGN=${CMAKE_CURRENT_SOURCE_DIR}/snapshots.yaml
                 OROWAN_TEST_STORE=${python_store} OROWAN=$<TARGET_FILE:orowan>
                 OROWAN_TEST_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}
                 /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_snapshots.py -v)
set_tests_properties(python_snapshots PROPERTIES LABELS "python" TIMEOUT 300
                     FIXTURES_REQUIRED "python_snapshot_store;python_tiny_store")

foreach(test store_labels reader export figures)
  add_test(NAME python_${test}
           COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}/python
                   OROWAN_TEST_STORE=${python_store} OROWAN=$<TARGET_FILE:orowan>
                   OROWAN_STORE_DOC=${PROJECT_SOURCE_DIR}/docs/store.md
                   OROWAN_TEST_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}
                   /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_${test}.py -v)
  set_tests_properties(python_${test} PROPERTIES LABELS "python;reduce" TIMEOUT 300
                       FIXTURES_REQUIRED python_tiny_store)
endforeach()

# The reader installed with pip into a venv (tests/python/test_install.sh), about 10 s.
add_test(NAME python_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_install.sh ${PROJECT_SOURCE_DIR}/python
                 ${python_store} ${CMAKE_CURRENT_BINARY_DIR}/install_venv)
set_tests_properties(python_install PROPERTIES LABELS "python" TIMEOUT 120
                     FIXTURES_REQUIRED python_tiny_store)
