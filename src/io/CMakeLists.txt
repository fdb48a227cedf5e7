# Files of the public contract (JSON, CSV, records) and pictures (Cairo), in two targets so that
# only the picture code links Cairo.
add_library(landsite_io STATIC files.cpp json_reader.cpp shape_input.cpp scenario_json.cpp scenario_text.cpp geojson.cpp targets.cpp records.cpp)
target_include_directories(landsite_io PUBLIC ${PROJECT_SOURCE_DIR}/include
                                       PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_io PUBLIC landsite_core PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
landsite_configure_target(landsite_io)

add_library(landsite_render STATIC render.cpp)
target_include_directories(landsite_render PUBLIC ${PROJECT_SOURCE_DIR}/include
                                           PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_render PUBLIC landsite_core landsite_io PRIVATE PkgConfig::CAIRO fmt::fmt)
landsite_configure_target(landsite_render)

# GIS vector layers through GDAL, in their own target so that reading JSON does not link GDAL.
add_library(landsite_gis STATIC gis.cpp)
target_include_directories(landsite_gis PUBLIC ${PROJECT_SOURCE_DIR}/include
                                        PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_gis PUBLIC landsite_io PRIVATE GDAL::GDAL nlohmann_json::nlohmann_json fmt::fmt)
landsite_configure_target(landsite_gis)

# Raster files through GDAL and the terrain chain (docs/terrain.md); only this target links GDAL.
add_library(landsite_raster STATIC raster.cpp terrain_job.cpp)
target_include_directories(landsite_raster PUBLIC ${PROJECT_SOURCE_DIR}/include
                                           PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_raster PUBLIC landsite_terrain landsite_geometry landsite_io
                                      PRIVATE GDAL::GDAL fmt::fmt)
landsite_configure_target(landsite_raster)
