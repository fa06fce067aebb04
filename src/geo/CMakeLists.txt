# The battlefield on the Earth, and exports to GIS and autopilot tools (docs/export.md).
find_library(GEOGRAPHICLIB_LIBRARY GeographicLib REQUIRED)
add_library(uavsim_geo STATIC
  export.cpp
  geo_reference.cpp
  geodesic.cpp
  geojson_checks.cpp
  json_text.cpp
  kml_export.cpp
  kml_time.cpp
  printed_degrees.cpp
  record_fields.cpp
  record_files.cpp
  run_features.cpp
  run_record.cpp
  team_record.cpp
  thin.cpp
  threat_import.cpp
  threat_lifetimes.cpp
)
target_include_directories(uavsim_geo PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_geo PUBLIC uavsim_sim PRIVATE ${GEOGRAPHICLIB_LIBRARY} uavsim_options)
