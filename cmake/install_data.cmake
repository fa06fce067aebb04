# What `cmake --install` puts beside the program and the Python module (their own rules are in
# src/cli and src/python): the shipped scenarios, the script `uavsim report` runs for
# report.png (found by src/cli/data_files.cpp under share/uavsim), and the documentation.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${CMAKE_INSTALL_DATADIR}/uavsim/scenarios
        FILES_MATCHING PATTERN "*.json")
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/campaign_report.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/uavsim/scripts)
file(GLOB uavsim_docs ${PROJECT_SOURCE_DIR}/docs/*.md)
install(FILES ${PROJECT_SOURCE_DIR}/README.md ${uavsim_docs} DESTINATION ${CMAKE_INSTALL_DOCDIR})
