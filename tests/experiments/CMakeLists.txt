# The experiments layer: statistics against hand-computed values, determinism across thread
# counts, folders written as a whole, and the montecarlo / experiment commands' exit codes.
landsite_add_test(experiments_tests summary_test.cpp trials_test.cpp output_test.cpp cli_test.cpp
                                    dispersion_test.cpp)
target_link_libraries(experiments_tests PRIVATE landsite_experiments landsite_io landsite_solve
                                                nlohmann_json::nlohmann_json)
