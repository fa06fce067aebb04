# Geo-referencing, export and import (label unit).
find_library(GEOGRAPHICLIB_LIBRARY GeographicLib REQUIRED)
uavsim_test(geo_test unit geo_test.cpp ground_test.cpp)
target_link_libraries(geo_test PRIVATE uavsim_geo uavsim_sim ${GEOGRAPHICLIB_LIBRARY})
