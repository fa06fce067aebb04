# The uavsim program end to end: exit statuses, messages, outputs (label unit).
uavsim_test(cli_test unit cli_test.cpp crash_safety_test.cpp campaign_cli_test.cpp export_cli_test.cpp
            run_folder_test.cpp)
target_link_libraries(cli_test PRIVATE uavsim_render nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE UAVSIM_EXE="$<TARGET_FILE:uavsim>")
add_dependencies(cli_test uavsim)
