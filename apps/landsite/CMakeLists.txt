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
  robust_options.cpp
  cmd_assess.cpp
)
target_include_directories(landsite PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(landsite PRIVATE
  landsite_io
  landsite_render
  landsite_experiments
  landsite_solve
  landsite_generate
  CLI11::CLI11
  fmt::fmt
  nlohmann_json::nlohmann_json
)
target_compile_definitions(landsite PRIVATE
  LANDSITE_DEFAULT_SCENARIO="${PROJECT_SOURCE_DIR}/examples/paper_map.json")
landsite_configure_target(landsite)
