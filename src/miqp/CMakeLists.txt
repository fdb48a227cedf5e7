# The paper's MIQP (Nelson & Schaub): formulation (Algs. 1-2), node QP, branch and bound (Alg. 3),
# the fine and coarse methods, and the CPLEX LP export.
add_library(landsite_miqp STATIC
  formulation.cpp
  node_qp.cpp
  branch_and_bound.cpp
  miqp_solver.cpp
  lp_export.cpp
)
target_include_directories(landsite_miqp PUBLIC ${PROJECT_SOURCE_DIR}/include
                                         PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_miqp PUBLIC landsite_core landsite_exact Eigen3::Eigen)
landsite_configure_target(landsite_miqp)
