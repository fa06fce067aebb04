# The uavsim program: argument parsing and wiring, no algorithms.
add_executable(uavsim
  cmd_campaign.cpp
  cmd_allocate.cpp
  cmd_compare.cpp
  cmd_export.cpp
  cmd_generate.cpp
  cmd_methods.cpp
  cmd_plan.cpp
  cmd_render.cpp
  cmd_report.cpp
  cmd_run.cpp
  cmd_sweep.cpp
  cmd_validate.cpp
  cmd_view.cpp
  data_files.cpp
  export_options.cpp
  interrupt.cpp
  main.cpp
  option_checks.cpp
  render_options.cpp
  run_team.cpp
  team_export.cpp
)
target_link_libraries(uavsim PRIVATE uavsim_geo uavsim_campaign uavsim_viewer uavsim_figure uavsim_sim uavsim_team uavsim_planner CLI11::CLI11 nlohmann_json::nlohmann_json uavsim_version uavsim_options)
uavsim_sanitizer_defaults(uavsim)
# uavsim report runs the figure script (data_files.cpp): installed, from <prefix>/share/uavsim
# found relative to the program's own folder; from a build tree, from the source tree.
# UAVSIM_REPORT_SCRIPT overrides both.
file(RELATIVE_PATH uavsim_bin_to_data_dir ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_DATADIR}/uavsim)
target_compile_definitions(uavsim PRIVATE
  UAVSIM_SOURCE_SCRIPT_DIR="${PROJECT_SOURCE_DIR}/scripts"
  UAVSIM_BIN_TO_DATA_DIR="${uavsim_bin_to_data_dir}")
install(TARGETS uavsim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
