# landsite_configure_target(<target>): warnings, assertions and sanitizers for our own targets only.
function(landsite_configure_target target)
  # -Werror=switch: a switch over an enum (the Planner's dispatch over Method) must name every
  # enumerator, so a method without a solver does not compile (docs/design.md).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror=switch)
  if(LANDSITE_FUZZ)
    # Coverage for libFuzzer in every target; the harnesses link the fuzzer's main
    # (cmake/LandsiteFuzz.cmake). A UBSan report must stop the run, so the fuzzer records it.
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link -fno-sanitize-recover=all)
  endif()
  if(LANDSITE_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${LANDSITE_SANITIZE} -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=${LANDSITE_SANITIZE})
    target_compile_definitions(${target} PRIVATE LANDSITE_ENABLE_ASSERTS=1)
  endif()
  if(CMAKE_BUILD_TYPE STREQUAL "Debug")
    target_compile_definitions(${target} PRIVATE LANDSITE_ENABLE_ASSERTS=1)
  endif()
endfunction()

# landsite_check_layer(<target> FORBIDS <target>...): fails the configuration when <target>
# links any of the forbidden targets, directly or through its dependencies (docs/design.md
# "Layers": io and render read files and draw pictures without any solver).
function(landsite_check_layer target)
  cmake_parse_arguments(arg "" "" "FORBIDS" ${ARGN})
  set(pending ${target})
  set(seen "")
  while(pending)
    list(POP_FRONT pending current)
    if(current IN_LIST seen OR NOT TARGET ${current})
      continue()
    endif()
    list(APPEND seen ${current})
    get_target_property(links ${current} LINK_LIBRARIES)
    get_target_property(interface ${current} INTERFACE_LINK_LIBRARIES)
    foreach(dep IN LISTS links interface)
      string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" dep "${dep}")
      if(dep IN_LIST arg_FORBIDS)
        message(FATAL_ERROR "${target} must not depend on ${dep} (it does through ${current}); "
                            "see docs/design.md \"Layers\"")
      endif()
      if(dep AND NOT dep MATCHES "-NOTFOUND$")
        list(APPEND pending ${dep})
      endif()
    endforeach()
  endwhile()
endfunction()

# The sanitizer runtimes' options for every test of `target` (and the landsite processes they
# start, which inherit the environment):
# - a sanitizer report exits 86, not 1, so that no test mistakes it for landsite's "overlap"
#   exit code (FORMATS.md); UBSan stops at its first report instead of printing and going on;
# - LeakSanitizer skips the leaks listed in cmake/lsan.supp (libraries we do not own).
# gtest_discover_tests splits a list given to PROPERTIES into separate arguments, so the
# variables are set by a file that CTest reads after the discovered tests (TEST_INCLUDE_FILES),
# through ENVIRONMENT_MODIFICATION, which leaves the suite's own ENVIRONMENT alone.
set(LANDSITE_SANITIZER_EXIT_CODE 86)
set(LANDSITE_SANITIZER_ENVIRONMENT
    "ASAN_OPTIONS=set:exitcode=${LANDSITE_SANITIZER_EXIT_CODE}"
    "UBSAN_OPTIONS=set:halt_on_error=1:print_stacktrace=1:exitcode=${LANDSITE_SANITIZER_EXIT_CODE}"
    "LSAN_OPTIONS=set:suppressions=${CMAKE_CURRENT_LIST_DIR}/lsan.supp:print_suppressions=0")
function(landsite_sanitizer_environment target)
  set(file ${CMAKE_CURRENT_BINARY_DIR}/${target}_sanitizer_environment.cmake)
  file(WRITE ${file}
       "if(${target}_TESTS)\n"
       "  set_tests_properties(\${${target}_TESTS} PROPERTIES ENVIRONMENT_MODIFICATION\n"
       "                       [==[${LANDSITE_SANITIZER_ENVIRONMENT}]==])\n"
       "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${file})
endfunction()
