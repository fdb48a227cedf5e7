# From terrain to hazards (docs/terrain.md): hazard detection on height grids and conservative
# vectorisation of hazard cells. Pure code (GEOS for the outward simplification); reading and
# writing raster files is in landsite_raster (src/io).
find_package(PkgConfig REQUIRED)

add_library(landsite_terrain STATIC grid.cpp detect.cpp trace.cpp simplify.cpp)
target_include_directories(landsite_terrain PUBLIC ${PROJECT_SOURCE_DIR}/include
                                            PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_terrain PUBLIC landsite_geometry PRIVATE GEOS::geos_c fmt::fmt)
landsite_configure_target(landsite_terrain)
