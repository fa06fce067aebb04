# The uavsim program: argument parsing and wiring, no algorithms.
add_executable(uavsim
  cmd_campaign.cpp
  cmd_compare.cpp
  cmd_export.cpp
  cmd_generate.cpp
  cmd_plan.cpp
  cmd_render.cpp
  cmd_report.cpp
  cmd_run.cpp
  cmd_sweep.cpp
  cmd_validate.cpp
  cmd_view.cpp
  export_options.cpp
  interrupt.cpp
  main.cpp
  option_checks.cpp
  render_options.cpp
)
target_link_libraries(uavsim PRIVATE uavsim_geo uavsim_campaign uavsim_viewer uavsim_figure uavsim_sim uavsim_planner CLI11::CLI11 nlohmann_json::nlohmann_json uavsim_version uavsim_options)
uavsim_sanitizer_defaults(uavsim)
# uavsim report runs the figure script from the source tree (UAVSIM_REPORT_SCRIPT overrides).
target_compile_definitions(uavsim PRIVATE UAVSIM_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/scripts")
