# Experiments: the paper's Monte Carlo runs, hand-picked trials, statistics, figures and reports.
add_library(landsite_experiments STATIC
  trials.cpp summary.cpp plots.cpp folder.cpp montecarlo.cpp hand_picked.cpp paper_run.cpp)
target_include_directories(landsite_experiments PUBLIC ${PROJECT_SOURCE_DIR}/include
                                                PRIVATE ${PROJECT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(landsite_experiments
  PUBLIC landsite_solve landsite_io landsite_render
  PRIVATE PkgConfig::CAIRO fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
landsite_configure_target(landsite_experiments)
