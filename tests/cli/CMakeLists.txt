# The uavsim program end to end: exit statuses, messages, outputs (label unit).
uavsim_test(cli_test unit cli_test.cpp crash_safety_test.cpp campaign_cli_test.cpp export_cli_test.cpp
            run_folder_test.cpp install_layout_test.cpp team_cli_test.cpp)
target_link_libraries(cli_test PRIVATE uavsim_render uavsim_golden nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE UAVSIM_EXE="$<TARGET_FILE:uavsim>")
add_dependencies(cli_test uavsim)

# Output proportionate to the question: plan --json without the roadmap unless asked, peak
# memory of plan --json at 100,000 radars and of a run with 5,000 events (label unit).
uavsim_test(output_size_test unit output_size_test.cpp)
target_link_libraries(output_size_test PRIVATE uavsim_planner nlohmann_json::nlohmann_json)
target_include_directories(output_size_test PRIVATE ${PROJECT_SOURCE_DIR}/bench)  # scale_scenario.h
target_compile_definitions(output_size_test PRIVATE UAVSIM_EXE="$<TARGET_FILE:uavsim>")
add_dependencies(output_size_test uavsim)
