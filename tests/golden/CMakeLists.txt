# Golden answers: every method's records on the bundled examples and 1000 paper-map targets,
# byte for byte against the stored table (tests/data/golden/), through the real executable.
landsite_add_test(golden_tests golden_test.cpp ../cli/process.cpp)
target_link_libraries(golden_tests PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(golden_tests PRIVATE LANDSITE_EXE="$<TARGET_FILE:landsite>"
                                                LANDSITE_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
add_dependencies(golden_tests landsite)
