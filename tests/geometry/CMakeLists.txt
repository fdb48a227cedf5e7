# Geometry kernels: hand-made degenerate cases and fixed-seed property tests against brute force.
landsite_add_test(geometry_test polygon_test.cpp kernels_test.cpp property_test.cpp)
target_link_libraries(geometry_test PRIVATE landsite_geometry)
