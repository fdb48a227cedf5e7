# Library layers depend one way: geometry <- core <- solvers <- solve <- io <- apps/bindings.
# Private headers are included as "layer/file.hpp" from src/.
add_subdirectory(geometry)
add_subdirectory(core)
add_subdirectory(exact)
foreach(layer miqp circle generate)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
add_subdirectory(solve)
add_subdirectory(io)
