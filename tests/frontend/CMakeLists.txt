# The front-end layer: one record whichever way a solve comes in (the command line, the server,
# a campaign), and the option mapping they share.
landsite_add_test(frontend_tests records_identity_test.cpp ../cli/process.cpp)
target_link_libraries(frontend_tests PRIVATE landsite_server landsite_io
                                             nlohmann_json::nlohmann_json)
target_compile_definitions(frontend_tests PRIVATE LANDSITE_EXE="$<TARGET_FILE:landsite>"
                                                  LANDSITE_SOURCE_ROOT="${PROJECT_SOURCE_DIR}")
add_dependencies(frontend_tests landsite)
