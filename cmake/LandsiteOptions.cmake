# landsite_configure_target(<target>): warnings, assertions and sanitizers for our own targets only.
function(landsite_configure_target target)
  # -Werror=switch: a switch over an enum (the Planner's dispatch over Method) must name every
  # enumerator, so a method without a solver does not compile (docs/design.md).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Werror=switch)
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
