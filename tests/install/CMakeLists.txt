# The installed tree as a user gets it (docs/install.md): install into a fresh prefix, build a
# consumer project against it with find_package(landsite) and with pkg-config, run both, and
# run the installed command line with no scenario (it must find the installed example).
add_test(NAME install_consumer
         COMMAND ${CMAKE_COMMAND}
                 -DLANDSITE_BUILD_DIR=${PROJECT_BINARY_DIR}
                 -DLANDSITE_CONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DLANDSITE_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DLANDSITE_VERSION=${PROJECT_VERSION}
                 -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
# It installs the whole build tree and compiles a consumer twice; it runs alone so that the
# other suites' binaries are not being read while they are copied.
set_tests_properties(install_consumer PROPERTIES TIMEOUT 300 RUN_SERIAL ON)
