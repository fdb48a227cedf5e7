# Hazard detection and vectorisation (src/terrain), without GDAL: analytic terrains, a direct
# least-squares cross-check, and conservativeness checked with Boost.Geometry.
landsite_add_test(terrain_tests detect_test.cpp vectorise_test.cpp)
target_link_libraries(terrain_tests PRIVATE landsite_terrain landsite_io Eigen3::Eigen Boost::headers
                                            nlohmann_json::nlohmann_json)

# The chain of `landsite terrain` (run_terrain) on a hazard raster written by the test.
landsite_add_test(terrain_chain_tests chain_test.cpp)
target_link_libraries(terrain_chain_tests PRIVATE landsite_raster landsite_terrain)
