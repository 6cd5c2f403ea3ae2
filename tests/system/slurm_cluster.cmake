# A one-node Slurm cluster (munged, slurmctld, slurmd under a temporary folder)
# started by the test, and scripts/slurm/submit.sh --wait run on it: the split
# as a job array of two shards plus the merge must equal one `stegnav eval`,
# and a failing task must be named and the pending merge cancelled.
# Skipped (exit 77) only when slurm-wlm and munge are absent and cannot be
# installed (scripts/deps.sh slurm).
add_test(NAME "system: slurm one-node cluster runs a two-shard array and merge equal to one eval"
         COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/slurm_cluster_test.sh $<TARGET_FILE:stegnav> ${PROJECT_SOURCE_DIR})
set_tests_properties("system: slurm one-node cluster runs a two-shard array and merge equal to one eval"
                     PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600 PROCESSORS 2 RESOURCE_LOCK slurm_cluster LABELS system)
