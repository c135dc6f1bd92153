# Engine tests: HDF5 wrappers, store, lock file, scheduler, checkpoints and resume (label
# `engine`), and whole campaigns under mpirun with 1, 2 and 4 ranks (labels `engine;mpi`).
add_executable(engine_tests
  hdf5_wrappers_test.cpp
  lock_file_test.cpp
  run_executor_test.cpp
  scheduler_test.cpp
  store_test.cpp
  mpi_test_main.cpp)
target_link_libraries(engine_tests PRIVATE orowan_engine GTest::gtest)
gtest_discover_tests(engine_tests PROPERTIES LABELS engine DISCOVERY_TIMEOUT 60)
