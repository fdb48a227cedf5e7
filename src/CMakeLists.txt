# Library layers depend one way: geometry <- core <- solvers <- solve <- io <- apps/bindings.
# Each folder is one layer with its own CMakeLists.txt; private headers are included as
# "layer/file.hpp" from src/.
file(GLOB layer_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS */CMakeLists.txt)
foreach(list ${layer_lists})
  get_filename_component(layer ${list} DIRECTORY)
  add_subdirectory(${layer})
endforeach()
