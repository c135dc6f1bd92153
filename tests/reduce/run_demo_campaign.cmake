# Runs the demo campaign into STORE with MPIEXEC (3 ranks: a master and two workers), the same
# way scripts/demo does, so the reducer and its figures are checked on the real demo store.
# A store left by an earlier CTest run is resumed (nothing to do once it is complete); one that
# holds a different version of the campaign (exit 2) is replaced.
# Usage: cmake -DOROWAN=... -DMPIEXEC=... -DMPIEXEC_FLAGS="..." -DCAMPAIGN=... -DSTORE=...
#              -P run_demo_campaign.cmake
separate_arguments(flags UNIX_COMMAND "${MPIEXEC_FLAGS}")
function(run_demo result)
  execute_process(COMMAND ${MPIEXEC} ${flags} -np 3 ${OROWAN} run ${CAMPAIGN} --store ${STORE}
                  RESULT_VARIABLE code)
  set(${result} ${code} PARENT_SCOPE)
endfunction()
run_demo(code)
if(code EQUAL 2 AND EXISTS ${STORE})
  message(STATUS "${STORE} holds another version of the demo campaign: running it afresh")
  file(REMOVE_RECURSE ${STORE} ${STORE}.checkpoints ${STORE}.previous ${STORE}.lock)
  run_demo(code)
endif()
if(NOT code EQUAL 0)
  message(FATAL_ERROR "orowan run ${CAMPAIGN} --store ${STORE} exited with ${code}")
endif()
