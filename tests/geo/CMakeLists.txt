# Geo-referencing, export and import (label unit).
uavsim_test(geo_test unit geo_test.cpp)
target_link_libraries(geo_test PRIVATE uavsim_geo uavsim_sim)
