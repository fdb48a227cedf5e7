# One GoogleTest binary per layer, registered with CTest by gtest_discover_tests.

# What the suites share (tests/support/): the allocation counter (its object file replaces the
# global operator new only in binaries that call allocation_count), files (slurp, a temporary
# folder per test, the repository root and the bundled examples), the runner of the `landsite`
# executable (also as the user `nobody`, for the permission checks under root), and the scenario
# builders.
add_library(landsite_test_support STATIC support/alloc_counter.cpp support/files.cpp
                                         support/process.cpp support/unprivileged.cpp)
target_include_directories(landsite_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(landsite_test_support PUBLIC GTest::gtest landsite_io)
# The exit code of a sanitizer report (cmake/LandsiteOptions.cmake), for every suite that runs
# the executable through support/process.hpp.
target_compile_definitions(landsite_test_support PUBLIC
                           LANDSITE_SOURCE_ROOT="${PROJECT_SOURCE_DIR}"
                           LANDSITE_SANITIZER_EXIT_CODE=${LANDSITE_SANITIZER_EXIT_CODE})
# The executable that landsite_exe() names; built before any suite, since they all link this.
target_compile_definitions(landsite_test_support PRIVATE LANDSITE_EXE="$<TARGET_FILE:landsite>")
add_dependencies(landsite_test_support landsite)
landsite_configure_target(landsite_test_support)

function(landsite_add_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE landsite_test_support GTest::gtest GTest::gtest_main)
  landsite_configure_target(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "LANDSITE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  landsite_sanitizer_environment(${name})
endfunction()

file(GLOB suite_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS */CMakeLists.txt)
list(REMOVE_ITEM suite_lists support/CMakeLists.txt)
foreach(list ${suite_lists})
  get_filename_component(suite ${list} DIRECTORY)
  add_subdirectory(${suite})
endforeach()
