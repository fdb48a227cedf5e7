landsite_add_test(io_tests files_test.cpp json_reader_test.cpp scenario_json_test.cpp targets_test.cpp records_test.cpp)
target_link_libraries(io_tests PRIVATE landsite_io landsite_solve nlohmann_json::nlohmann_json)
