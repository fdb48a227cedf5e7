add_library(landsite_geometry STATIC polygon.cpp kernels.cpp shape_check.cpp decompose.cpp
                                      flat_vertices.cpp weighted.cpp polygon_offset.cpp)
target_include_directories(landsite_geometry PUBLIC ${PROJECT_SOURCE_DIR}/include
                                             PRIVATE ${PROJECT_SOURCE_DIR}/src)
# GEOS (LGPL-2.1) triangulates polygons with holes for the convex decomposition.
target_link_libraries(landsite_geometry PRIVATE GEOS::geos_c fmt::fmt)
landsite_configure_target(landsite_geometry)
