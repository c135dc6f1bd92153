# The kernel's scene written for LAMMPS (data file + input script), run with the Debian `lmp`
# and read back: the reference of the cross-check tests (tests/lammps) and the benchmark (bench).
add_library(orowan_lammps_reference
  lammps_data_file.cpp
  lammps_input_script.cpp
  lammps_loop_time.cpp
  lammps_output.cpp
  lammps_run.cpp)
target_include_directories(orowan_lammps_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(orowan_lammps_reference PUBLIC orowan_kernel spdlog::spdlog)
