# Touchdown errors measured: montecarlo --sigma against an independent count and independent
# verify calls, and `landsite experiment dispersion` (its poses verified, its offsets ordered in
# P), through the real executable.
landsite_add_test(dispersion_cli_tests dispersion_cli_test.cpp ../cli/process.cpp)
target_link_libraries(dispersion_cli_tests PRIVATE landsite_io landsite_core
                                                   nlohmann_json::nlohmann_json)
target_compile_definitions(dispersion_cli_tests PRIVATE LANDSITE_EXE="$<TARGET_FILE:landsite>"
                                                        LANDSITE_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
add_dependencies(dispersion_cli_tests landsite)
