# The command line through the real executable: every bad input, and the main jobs end to end.
landsite_add_test(cli_tests process.cpp bad_input_test.cpp end_to_end_test.cpp shapes_cli_test.cpp)
target_link_libraries(cli_tests PRIVATE landsite_io landsite_core nlohmann_json::nlohmann_json
                                        fmt::fmt Boost::headers PkgConfig::CAIRO)
target_compile_definitions(cli_tests PRIVATE LANDSITE_EXE="$<TARGET_FILE:landsite>"
                                             LANDSITE_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
# The tests run the executable: build it first.
add_dependencies(cli_tests landsite)
