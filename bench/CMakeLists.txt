# Benchmarks (not tests): orowan against LAMMPS on the same system, printed as ratios.
file(GLOB OROWAN_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${OROWAN_BENCH_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE orowan_kernel orowan_stats orowan_lammps_reference CLI11::CLI11)
endforeach()

# `cmake --build <build> --target run_lammps_comparison` builds and runs the comparison
# (bench/run does the same from a fresh checkout, configuring a Release build first).
add_custom_target(run_lammps_comparison
  COMMAND lammps_comparison
  DEPENDS lammps_comparison
  USES_TERMINAL
  COMMENT "orowan against LAMMPS, mu_p = 0 and 0.1 (several minutes)")

# The speed-against-error report (bench/accuracy.md): steady values from the reducer, the plot
# by bench/accuracy_plot.py with the Python configured in reduce/ (Debian's matplotlib).
if(TARGET accuracy)
  target_link_libraries(accuracy PRIVATE orowan_reduce orowan_engine)
  target_compile_definitions(accuracy PRIVATE
    OROWAN_PYTHON="${OROWAN_PYTHON}"
    OROWAN_ACCURACY_PLOT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/accuracy_plot.py")
endif()

# mu_b against the tangential damping scheme and step (docs/performance.md, "Damping beyond the
# spin bound"): the reducer's validity measures.
if(TARGET damping_accuracy)
  target_link_libraries(damping_accuracy PRIVATE orowan_reduce)
endif()
