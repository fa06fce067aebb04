# Mission figures: sim::World (and team::TeamWorld) -> render::Scene, and the headless outputs of a run.
add_library(uavsim_figure STATIC
  compare_scene.cpp
  density_style.cpp
  field_layers.cpp
  heat_layer.cpp
  layers.cpp
  mission_scene.cpp
  overlay_placement.cpp
  run_renderer.cpp
  team_scene.cpp
)
target_include_directories(uavsim_figure PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_figure PUBLIC uavsim_sim uavsim_team uavsim_render PRIVATE uavsim_options)
