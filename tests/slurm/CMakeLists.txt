# A campaign on a private single-node Slurm cluster (slurm-wlm and munge on loopback, every file
# in the build folder) equals the same campaign run locally (label slurm). It needs root, as in
# CI; where the cluster cannot start, the test fails saying why: it is never skipped.
add_test(NAME Slurm.CampaignAsAJobArrayEqualsTheLocalRun
  COMMAND bash ${PROJECT_SOURCE_DIR}/tests/slurm/slurm_campaign_test.sh
          $<TARGET_FILE:uavsim> ${PROJECT_SOURCE_DIR}/tests/slurm/campaign-16.json
          ${CMAKE_CURRENT_BINARY_DIR}/slurm_work)
# Above the test's own 600 s limit, so that its trap always stops the daemons.
set_tests_properties(Slurm.CampaignAsAJobArrayEqualsTheLocalRun PROPERTIES TIMEOUT 900 LABELS slurm)
