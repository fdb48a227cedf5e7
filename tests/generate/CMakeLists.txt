# The boulder-field generator behind `landsite generate`.
landsite_add_test(generate_tests generate_test.cpp)
target_link_libraries(generate_tests PRIVATE landsite_generate landsite_io nlohmann_json::nlohmann_json)
