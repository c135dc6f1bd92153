# Engine tests: HDF5 wrappers, store, lock file, scheduler, checkpoints and resume (label
# `engine`), and whole campaigns under mpirun with 1, 2 and 4 ranks (labels `engine;mpi`).
add_executable(engine_tests
  checkpoint_series_test.cpp
  damaged_checkpoint_test.cpp
  hdf5_wrappers_test.cpp
  kernel_path_provenance_test.cpp
  lock_file_test.cpp
  run_driver_test.cpp
  run_executor_test.cpp
  scheduler_test.cpp
  stopping_rule_test.cpp
  store_test.cpp
  worker_fault_test.cpp
  mpi_test_main.cpp)
target_link_libraries(engine_tests PRIVATE orowan_engine GTest::gtest)
gtest_discover_tests(engine_tests PROPERTIES LABELS engine DISCOVERY_TIMEOUT 60)

# Whole campaigns (bash drivers + /usr/bin/python3 h5py checks) under mpirun with 1, 2, 3 and 4
# ranks, oversubscribed. Each works in its own temporary directory.
find_program(OROWAN_H5DIFF h5diff)
set(OROWAN_CAMPAIGN_TESTS
  campaign_rank_counts    # identical /results for 1, 2, 4 ranks; master CPU < 2% of a core
  campaign_kill_resume    # kill -9 of the whole job, twice, then resume: identical results
  campaign_signal_resume  # SIGTERM/SIGINT/SIGUSR1: checkpoint, exit 3, resume: identical
  campaign_refusals       # unstable dt + blow-up, store in use, foreign store, extension
  campaign_adaptive_stop  # early stops recorded, kill/resume stops at the same step, reducer
  campaign_snapshot_resume  # snapshots: SIGTERM, resume on 1 rank: identical /results
  campaign_time_step_verdict  # validity verdict, stable dt per run, same strains, ranks, resume
  campaign_kernel_path     # a store continues on its recorded kernel path only
  campaign_storage_faults  # disk too small / full mid-run / read-only: exit 5 in seconds, resume
  campaign_damage          # truncated, flipped checkpoints and relaxed state; directory removed
  campaign_lost_worker)    # a worker SIGKILLed or SIGSTOPped: the job ends in seconds, resume
string(REPLACE ";" " " OROWAN_MPIEXEC_FLAG_TEXT "${OROWAN_MPIEXEC_FLAGS}")
foreach(test ${OROWAN_CAMPAIGN_TESTS})
  add_test(NAME engine_${test}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${test}_test.sh $<TARGET_FILE:orowan>
                   ${MPIEXEC_EXECUTABLE} "${OROWAN_MPIEXEC_FLAG_TEXT}" ${OROWAN_H5DIFF})
  set_tests_properties(engine_${test} PROPERTIES LABELS "engine;mpi" TIMEOUT 600)
endforeach()
set_tests_properties(engine_campaign_refusals PROPERTIES LABELS "engine;mpi;hard")
set_tests_properties(engine_campaign_kernel_path PROPERTIES SKIP_RETURN_CODE 77)
# Mounts a tmpfs: skipped (exit 77) unless run as root, as in CI.
set_tests_properties(engine_campaign_storage_faults PROPERTIES SKIP_RETURN_CODE 77)
