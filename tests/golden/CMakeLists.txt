# Golden answers: every method's records on the bundled examples and 1000 paper-map targets,
# byte for byte against the stored table (tests/data/golden/), through the real executable.
landsite_add_test(golden_tests golden_test.cpp)
target_link_libraries(golden_tests PRIVATE nlohmann_json::nlohmann_json)
