landsite_add_test(io_tests files_test.cpp json_reader_test.cpp scenario_json_test.cpp shapes_test.cpp targets_test.cpp records_test.cpp)
target_link_libraries(io_tests PRIVATE landsite_io landsite_solve nlohmann_json::nlohmann_json)
# GIS layers through GDAL; test files are made by GDAL's own ogr2ogr.
find_program(LANDSITE_OGR2OGR ogr2ogr REQUIRED)
landsite_add_test(gis_tests gis_test.cpp gis_crs_test.cpp)
target_link_libraries(gis_tests PRIVATE landsite_gis)
target_compile_definitions(gis_tests PRIVATE LANDSITE_OGR2OGR="${LANDSITE_OGR2OGR}")
# Rasters refused from their header; the test files are written through GDAL's own API.
landsite_add_test(raster_header_tests raster_header_test.cpp)
target_link_libraries(raster_header_tests PRIVATE landsite_raster GDAL::GDAL)
