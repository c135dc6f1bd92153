# GoogleTest suites, one folder per part of the architecture; each registers its tests with
# CTest (gtest_discover_tests) and labels them (stats, kernel, lammps, campaign, engine, mpi,
# reduce, slurm, hard, cli, docs).
include(GoogleTest)
set(OROWAN_MPIEXEC_FLAGS --allow-run-as-root --oversubscribe)
foreach(suite stats kernel lammps campaign store engine reduce python slurm hard accuracy cli docs)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${suite}/CMakeLists.txt)
    add_subdirectory(${suite})
  endif()
endforeach()
