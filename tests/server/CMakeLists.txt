# landsite serve: the Service without sockets (GoogleTest), then the real executable over HTTP
# (plain requests for every error status, a load test) and in headless Chromium (Selenium).
landsite_add_test(server_tests service_test.cpp http_server_test.cpp http_limits_test.cpp)
target_link_libraries(server_tests PRIVATE landsite_server landsite_io nlohmann_json::nlohmann_json
                                           PkgConfig::HTTPLIB)

# Debian's interpreter, which python3-selenium installs for (another python3 first on the PATH
# may not have it).
find_program(LANDSITE_TEST_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT LANDSITE_TEST_PYTHON)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
  set(LANDSITE_TEST_PYTHON ${Python3_EXECUTABLE})
endif()
set(landsite_server_env
    "LANDSITE_CLI=$<TARGET_FILE:landsite>"
    "LANDSITE_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "LANDSITE_TEST_OUTPUT=${CMAKE_CURRENT_BINARY_DIR}"
    "PYTHONDONTWRITEBYTECODE=1")
foreach(suite api load browser)
  add_test(NAME server_${suite} COMMAND ${LANDSITE_TEST_PYTHON} -m unittest -v test_${suite}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(server_${suite} PROPERTIES ENVIRONMENT "${landsite_server_env}" TIMEOUT 300)
endforeach()
