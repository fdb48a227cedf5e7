# Touchdown errors measured: montecarlo --sigma against an independent count and independent
# verify calls, and `landsite experiment dispersion` (its poses verified, its offsets ordered in
# P), through the real executable.
landsite_add_test(dispersion_cli_tests dispersion_cli_test.cpp)
target_link_libraries(dispersion_cli_tests PRIVATE landsite_io landsite_core
                                                   nlohmann_json::nlohmann_json)
