# Campaigns: generated families, campaign files and their expansion (unit), running and
# resuming campaigns and their report (sim).
uavsim_test(campaign_plan_test unit scenario_family_test.cpp campaign_plan_test.cpp)
target_link_libraries(campaign_plan_test PRIVATE uavsim_campaign)

uavsim_test(campaign_runner_test sim campaign_runner_test.cpp)
target_link_libraries(campaign_runner_test PRIVATE uavsim_campaign uavsim_io)
