# The team: which UAV attacks which targets in which order (docs/teams.md). No dependencies:
# leg costs in, routes out.
add_library(uavsim_team STATIC allocation.cpp)
target_include_directories(uavsim_team PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(uavsim_team PRIVATE uavsim_options)
