# The command line: parse arguments, call the library, print. Each subcommand in its own file.
add_executable(landsite
  main.cpp
  cli_common.cpp
  cmd_solve.cpp
  cmd_verify.cpp
  cmd_render.cpp
  cmd_generate.cpp
  cmd_export_miqp.cpp
  cmd_montecarlo.cpp
  cmd_experiment.cpp
  cmd_convert.cpp
  cmd_terrain.cpp
  cmd_serve.cpp
  cmd_campaign.cpp
  cmd_assess.cpp
)
target_include_directories(landsite PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(landsite PRIVATE
  landsite_frontend
  landsite_io
  landsite_gis
  landsite_render
  landsite_experiments
  landsite_campaign
  landsite_solve
  landsite_miqp
  landsite_generate
  landsite_raster
  landsite_server
  CLI11::CLI11
  fmt::fmt
  nlohmann_json::nlohmann_json
)
# The bundled examples: installed under share/landsite/examples, found relative to the
# executable; the source tree's copy for the executable in the build tree (cli_common.cpp).
include(GNUInstallDirs)
file(RELATIVE_PATH landsite_examples_from_bin
     /prefix/${CMAKE_INSTALL_BINDIR} /prefix/${CMAKE_INSTALL_DATADIR}/landsite/examples)
set_property(SOURCE cli_common.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  LANDSITE_EXAMPLES_FROM_BIN="${landsite_examples_from_bin}"
  LANDSITE_SOURCE_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
# `landsite --version`: the version and the commit (git describe, at configure time; CMake runs
# again when HEAD moves, so the text follows new commits). Only main.cpp sees them, so a new
# commit recompiles one file.
include(LandsiteGitDescribe)
landsite_git_describe(landsite_git_describe)
set_property(SOURCE main.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  LANDSITE_VERSION="${PROJECT_VERSION}" LANDSITE_GIT_DESCRIBE="${landsite_git_describe}")
landsite_configure_target(landsite)
