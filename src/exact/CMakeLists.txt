# The exact solver: configuration-space obstacles and the nearest free point per heading, the
# sweep over headings and the certified branch and bound over heading intervals.
add_library(landsite_exact STATIC free_point.cpp obstacle_cache.cpp hazard_growth.cpp
                                  interval_relaxation.cpp contact_centre.cpp heading_solver.cpp
                                  sweep_solver.cpp exact_solver.cpp symmetry.cpp)
target_include_directories(landsite_exact PUBLIC ${PROJECT_SOURCE_DIR}/include
                                          PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_exact PUBLIC landsite_core)
landsite_configure_target(landsite_exact)
