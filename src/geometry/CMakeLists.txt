add_library(landsite_geometry STATIC polygon.cpp kernels.cpp)
target_include_directories(landsite_geometry PUBLIC ${PROJECT_SOURCE_DIR}/include
                                             PRIVATE ${PROJECT_SOURCE_DIR}/src)
landsite_configure_target(landsite_geometry)
