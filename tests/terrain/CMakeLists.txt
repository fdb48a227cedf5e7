# Hazard detection and vectorisation (src/terrain), without GDAL: analytic terrains, a direct
# least-squares cross-check, and conservativeness checked with Boost.Geometry.
landsite_add_test(terrain_tests detect_test.cpp vectorise_test.cpp)
target_link_libraries(terrain_tests PRIVATE landsite_terrain landsite_io Eigen3::Eigen Boost::headers
                                            nlohmann_json::nlohmann_json)
