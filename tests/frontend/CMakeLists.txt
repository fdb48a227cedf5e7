# The front-end layer: one record whichever way a solve comes in (the command line, the server,
# a campaign), and the option mapping they share.
landsite_add_test(frontend_tests records_identity_test.cpp)
target_link_libraries(frontend_tests PRIVATE landsite_server landsite_io
                                             nlohmann_json::nlohmann_json)
