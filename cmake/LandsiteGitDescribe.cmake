# landsite_git_describe(<out>): `git describe --always --dirty` of the source tree, "unknown"
# without git or outside a checkout (a source archive). CMake is made to run again when HEAD or
# the branch it names moves, so the text names the commit that is built.
function(landsite_git_describe out)
  set(${out} "unknown" PARENT_SCOPE)
  find_package(Git QUIET)
  if(NOT GIT_FOUND)
    return()
  endif()
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE described OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE rc ERROR_QUIET)
  if(NOT rc EQUAL 0 OR NOT described)
    return()
  endif()
  set(${out} "${described}" PARENT_SCOPE)
  # HEAD, and the branch it names when that is a loose ref file (a packed ref only moves
  # through a commit, which rewrites the loose file).
  set(refs HEAD)
  execute_process(COMMAND ${GIT_EXECUTABLE} symbolic-ref -q HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE branch OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(branch)
    list(APPEND refs ${branch})
  endif()
  foreach(ref IN LISTS refs)
    execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --path-format=absolute --git-path ${ref}
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                    OUTPUT_VARIABLE ref_file OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(ref_file AND EXISTS "${ref_file}")
      set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                   "${ref_file}")
    endif()
  endforeach()
endfunction()
