# Method dispatch over every solver.
add_library(landsite_solve STATIC planner.cpp robust_planning.cpp)
target_include_directories(landsite_solve PUBLIC ${PROJECT_SOURCE_DIR}/include
                                          PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_solve PUBLIC landsite_core landsite_exact landsite_circle landsite_miqp
                                     landsite_robust)
landsite_configure_target(landsite_solve)
