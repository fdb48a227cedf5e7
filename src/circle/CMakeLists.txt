# The non-conforming baseline: the lander's enclosing circle, exact nearest safe centre.
add_library(landsite_circle STATIC rounded_geometry.cpp free_centre.cpp circle_solver.cpp)
target_include_directories(landsite_circle PUBLIC ${PROJECT_SOURCE_DIR}/include
                                           PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_circle PUBLIC landsite_core)
landsite_configure_target(landsite_circle)
