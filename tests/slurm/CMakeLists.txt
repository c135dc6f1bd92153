# The cluster path under a real Slurm (slurm/README.md): a private single-node Slurm on
# localhost runs campaigns/tiny.yaml through slurm/campaign.sbatch, interrupted and requeued,
# and its store must equal the uninterrupted campaign's. Needs root and the packages slurmctld
# slurmd slurm-client munge (scripts/setup --with-slurm); without them the script exits 77 and
# CTest reports the test as skipped. RUN_SERIAL: it occupies the machine's cores for a few minutes
# and times its own steps.
add_test(NAME slurm.campaign_through_requeues
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/campaign_through_requeues.sh
                 $<TARGET_FILE:orowan> ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm.campaign_through_requeues PROPERTIES
                     LABELS slurm
                     SKIP_RETURN_CODE 77
                     RUN_SERIAL TRUE
                     TIMEOUT 900)
