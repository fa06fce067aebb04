# Campaigns: generated scenario families, campaign files, running thousands of missions
# (sharded, resumable) and gathering their results (docs/campaigns.md).
add_library(uavsim_campaign STATIC
  campaign_plan.cpp
  campaign_report.cpp
  campaign_runner.cpp
  campaign_spec.cpp
  progress_line.cpp
  scenario_family.cpp
)
target_include_directories(uavsim_campaign PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_campaign PUBLIC uavsim_sim nlohmann_json::nlohmann_json PRIVATE uavsim_figure uavsim_team uavsim_io uavsim_options)
