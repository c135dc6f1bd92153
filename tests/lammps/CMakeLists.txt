# Cross-checks against LAMMPS (label `lammps`): the same state and parameters run by `lmp`
# through reference/, compared particle by particle and step by step. Each test skips with a
# message if `lmp` is not on PATH (CI installs the Debian package `lammps`).
add_executable(lammps_cross_check_tests
  lammps_loop_time_test.cpp
  relaxation_cross_check_test.cpp
  relaxed_crystal.cpp
  restitution_cross_check_test.cpp
  shear_cross_check_test.cpp)
target_link_libraries(lammps_cross_check_tests PRIVATE orowan_lammps_reference GTest::gtest_main)

# The reducer's validity verdict on LAMMPS' own series of an audited cell.
add_executable(lammps_validity_cross_check_tests validity_cross_check_test.cpp)
target_link_libraries(lammps_validity_cross_check_tests PRIVATE orowan_lammps_reference
                      orowan_reduce GTest::gtest_main)
gtest_discover_tests(lammps_validity_cross_check_tests PROPERTIES LABELS lammps TIMEOUT 600)
gtest_discover_tests(lammps_cross_check_tests PROPERTIES LABELS lammps TIMEOUT 600)
