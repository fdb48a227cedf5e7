# One GoogleTest binary per layer, registered with CTest by gtest_discover_tests.
function(landsite_add_test name)
  add_executable(${name} ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE GTest::gtest GTest::gtest_main)
  landsite_configure_target(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "LANDSITE_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  landsite_sanitizer_environment(${name})
endfunction()

file(GLOB suite_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS */CMakeLists.txt)
foreach(list ${suite_lists})
  get_filename_component(suite ${list} DIRECTORY)
  add_subdirectory(${suite})
endforeach()
