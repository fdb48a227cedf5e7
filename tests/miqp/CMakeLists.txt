# The paper's MIQP: node QP by construction, formulation, branch and bound against enumeration,
# the fine and coarse methods on the public maps, the LP export. CGAL only in miqp_cgal_test.
landsite_add_test(miqp_test
  node_qp_test.cpp
  formulation_test.cpp
  bnb_test.cpp
  solver_test.cpp
  lp_export_test.cpp
  export_reach_test.cpp
  time_limit_test.cpp
)
target_link_libraries(miqp_test PRIVATE landsite_miqp landsite_solve landsite_io)

# The node QP against CGAL's exact QP solver: the only test that includes CGAL.
find_package(CGAL REQUIRED)
landsite_add_test(miqp_cgal_test node_qp_cgal_test.cpp)
target_link_libraries(miqp_cgal_test PRIVATE landsite_miqp CGAL::CGAL)

# `landsite export-miqp` end to end, through the built command line.
landsite_add_test(miqp_cli_test cli_export_test.cpp)
