# Synthetic scenarios: power-law boulder fields for tests, benchmarks and `landsite generate`.
add_library(landsite_generate STATIC boulder_field.cpp terrain_dem.cpp)
target_include_directories(landsite_generate PUBLIC ${PROJECT_SOURCE_DIR}/include
                                             PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_generate PUBLIC landsite_geometry landsite_core landsite_terrain
                                        PRIVATE fmt::fmt)
landsite_configure_target(landsite_generate)
