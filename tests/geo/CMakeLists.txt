# Geo-referencing, export and import (label unit); gdal_test and team_export_test run GDAL's
# ogr2ogr and ogrinfo (Debian's gdal-bin) and the uavsim program.
find_library(GEOGRAPHICLIB_LIBRARY GeographicLib REQUIRED)
uavsim_test(geo_test unit geo_test.cpp ground_test.cpp coordinates_test.cpp lifetimes_test.cpp
            import_test.cpp gdal_test.cpp ground_units_test.cpp team_export_test.cpp)
target_link_libraries(geo_test PRIVATE uavsim_geo uavsim_sim ${GEOGRAPHICLIB_LIBRARY})
target_compile_definitions(geo_test PRIVATE UAVSIM_EXE="$<TARGET_FILE:uavsim>")
add_dependencies(geo_test uavsim)
