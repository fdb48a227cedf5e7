# `landsite terrain` and `landsite generate --dem` through the real executable, on GeoTIFF and
# ASCII-grid files written by GDAL in the tests: bad inputs, conservativeness of the written
# polygons against the written hazard raster.
landsite_add_test(terrain_cli_tests terrain_cli_test.cpp)
target_link_libraries(terrain_cli_tests PRIVATE landsite_raster landsite_terrain GDAL::GDAL
                                                nlohmann_json::nlohmann_json Boost::headers fmt::fmt)
