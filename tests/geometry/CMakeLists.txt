# Geometry kernels: hand-made degenerate cases and fixed-seed property tests against brute force.
landsite_add_test(geometry_test polygon_test.cpp kernels_test.cpp property_test.cpp)
target_link_libraries(geometry_test PRIVATE landsite_geometry)
# The brute-force references and shape generators are the benchmarks' too (bench/reference/).
target_include_directories(geometry_test PRIVATE ${PROJECT_SOURCE_DIR}/bench)
# Shapes of any form: validation and the convex decomposition against Boost.Geometry and CGAL's
# optimal convex partition (GPL, test-only reference).
find_package(CGAL REQUIRED)
landsite_add_test(shape_test decompose_test.cpp shape_check_test.cpp)
target_link_libraries(shape_test PRIVATE landsite_geometry Boost::headers CGAL::CGAL)
target_include_directories(shape_test PRIVATE ${PROJECT_SOURCE_DIR}/bench)
