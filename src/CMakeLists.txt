# Library layers depend one way (docs/design.md "Layers"): geometry <- core <- solvers <- solve
# <- front end <- experiments, campaign, server <- the command line and the Python module. Each
# folder is one layer with its own CMakeLists.txt; private headers are included as
# "layer/file.hpp" from src/, and a layer may include only those of the layers it links
# (cmake/LandsiteLayers.cmake).
file(GLOB layer_lists RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} CONFIGURE_DEPENDS */CMakeLists.txt)
foreach(list ${layer_lists})
  get_filename_component(layer ${list} DIRECTORY)
  add_subdirectory(${layer})
endforeach()
