# The command line as a user meets it (label `cli`): what `orowan` says about files that are no
# store, colour in logs, diagnostics on stderr in compiler form, output paths checked before
# any work, and the installed tree. Bash drivers in the style of tests/engine/*.sh, each in its
# own temporary directory (tests/engine/campaign_test_lib.sh).
string(REPLACE ";" " " OROWAN_CLI_MPIEXEC_FLAG_TEXT "${OROWAN_MPIEXEC_FLAGS}")
foreach(test not_a_store log_color diagnostics output_paths status_json status_groups plan_warning
             plan_kernel_path plan_memory simulate_store status_eta)
  add_test(NAME cli_${test}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${test}_test.sh $<TARGET_FILE:orowan>
                   ${MPIEXEC_EXECUTABLE} "${OROWAN_CLI_MPIEXEC_FLAG_TEXT}")
  set_tests_properties(cli_${test} PROPERTIES LABELS "cli" TIMEOUT 300)
endforeach()
# Installs this build into a temporary prefix (needs the binary built: run after the build).
add_test(NAME cli_install
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND}
                 ${PROJECT_BINARY_DIR})
set_tests_properties(cli_install PROPERTIES LABELS "cli" TIMEOUT 300)
