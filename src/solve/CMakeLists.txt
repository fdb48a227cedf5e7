# Method dispatch over every solver.
add_library(landsite_solve STATIC planner.cpp planner_core.cpp solver_factories.cpp local_frame.cpp
                                  robust_planning.cpp)
target_include_directories(landsite_solve PUBLIC ${PROJECT_SOURCE_DIR}/include
                                          PRIVATE ${PROJECT_SOURCE_DIR}/src)
# PRIVATE: the public header (landsite/solve.hpp) includes no solver header, so a user of the
# Planner does not see the solvers' internals (nor Eigen, which the MIQP uses).
target_link_libraries(landsite_solve PUBLIC landsite_core
                                     PRIVATE landsite_exact landsite_circle landsite_miqp
                                             landsite_robust)
landsite_configure_target(landsite_solve)
