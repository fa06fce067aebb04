# The simulation library: time, the world, its flight and its recording, with the writers of its
# reports (summary.json, plans.json).
add_library(uavsim_sim STATIC
  json_report.cpp
  json_stream.cpp
  flight.cpp
  summary.cpp
  threat_events.cpp
  world.cpp
)
target_include_directories(uavsim_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_sim PUBLIC uavsim_io uavsim_planner uavsim_scenario nlohmann_json::nlohmann_json PRIVATE uavsim_options)
