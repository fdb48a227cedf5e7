# Geometry kernels: hand-made degenerate cases and fixed-seed property tests against brute force.
landsite_add_test(geometry_test polygon_test.cpp kernels_test.cpp property_test.cpp)
target_link_libraries(geometry_test PRIVATE landsite_geometry)
# Shapes of any form: validation and the convex decomposition against Boost.Geometry and CGAL's
# optimal convex partition (GPL, test-only reference).
find_package(CGAL REQUIRED)
landsite_add_test(shape_test decompose_test.cpp shape_check_test.cpp)
target_link_libraries(shape_test PRIVATE landsite_geometry Boost::headers CGAL::CGAL)
