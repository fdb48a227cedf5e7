# The command line through the real executable: every bad input, the main jobs end to end,
# every option with its effect and every error path.
landsite_add_test(cli_tests bad_input_test.cpp end_to_end_test.cpp error_paths_test.cpp
                            options_test.cpp sanitizer_test.cpp shapes_cli_test.cpp)
target_link_libraries(cli_tests PRIVATE landsite_io landsite_core nlohmann_json::nlohmann_json
                                        fmt::fmt Boost::headers PkgConfig::CAIRO)

# The error paths no command-line input reaches, through the library's entry points.
landsite_add_test(library_error_paths_tests library_error_paths_test.cpp)
target_link_libraries(library_error_paths_tests PRIVATE landsite_terrain landsite_geometry
                      landsite_robust landsite_server landsite_generate nlohmann_json::nlohmann_json)

# A sanitizer report exits LANDSITE_SANITIZER_EXIT_CODE: checked on a program with deliberate
# defects, built with the same sanitizer flags (sanitizer_test.cpp).
add_executable(sanitizer_probe sanitizer_probe.cpp)
landsite_configure_target(sanitizer_probe)
add_dependencies(cli_tests sanitizer_probe)
string(FIND "${LANDSITE_SANITIZE}" "address" landsite_asan_at)
string(FIND "${LANDSITE_SANITIZE}" "undefined" landsite_ubsan_at)
target_compile_definitions(
  cli_tests PRIVATE LANDSITE_SANITIZER_PROBE="$<TARGET_FILE:sanitizer_probe>"
                    LANDSITE_SANITIZER_EXIT_CODE=${LANDSITE_SANITIZER_EXIT_CODE}
                    LANDSITE_SANITIZE_ADDRESS=$<IF:$<EQUAL:${landsite_asan_at},-1>,0,1>
                    LANDSITE_SANITIZE_UNDEFINED=$<IF:$<EQUAL:${landsite_ubsan_at},-1>,0,1>)

# A missing or unknown subcommand, a bad positive number, degrees as given.
landsite_add_test(usage_tests usage_test.cpp)
target_link_libraries(usage_tests PRIVATE landsite_core nlohmann_json::nlohmann_json)
