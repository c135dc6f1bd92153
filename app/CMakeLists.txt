# The `orowan` executable: one file per subcommand (app/*_command.cpp), registered in main.cpp.
file(GLOB OROWAN_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(orowan ${OROWAN_APP_SOURCES})
target_link_libraries(orowan PRIVATE orowan_engine orowan_reduce orowan_claims CLI11::CLI11)
set_target_properties(orowan PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# `cmake --install BUILD --prefix P`: P/bin/orowan; the figure script in P/share/orowan/
# (reduce/CMakeLists.txt), where `orowan reduce` looks for it from bin/../share/orowan.
install(TARGETS orowan RUNTIME DESTINATION bin)
# `orowan plan --walltime` prints an sbatch line with the batch script of the source tree when
# the binary is not installed (an installed one finds bin/../share/orowan/slurm/).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/plan_command.cpp PROPERTIES
  COMPILE_DEFINITIONS "OROWAN_SBATCH_SOURCE=\"${PROJECT_SOURCE_DIR}/slurm/campaign.sbatch\"")
