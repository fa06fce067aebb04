# The simulation library: scenarios, time, the world and its recording.
add_library(uavsim_sim STATIC
  json_reader.cpp
  json_report.cpp
  json_stream.cpp
  flight.cpp
  scenario.cpp
  summary.cpp
  world.cpp
)
target_include_directories(uavsim_sim PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_sim PUBLIC uavsim_io uavsim_planner nlohmann_json::nlohmann_json PRIVATE uavsim_options)
