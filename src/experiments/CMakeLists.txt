# Experiments: the paper's Monte Carlo runs, hand-picked trials, statistics, figures and reports.
add_library(landsite_experiments STATIC
  trials.cpp summary.cpp plots.cpp folder.cpp montecarlo.cpp trials_csv.cpp summary_json.cpp
  report_markdown.cpp montecarlo_figures.cpp montecarlo_report.cpp hand_picked.cpp paper_run.cpp
  touchdowns.cpp dispersion.cpp)
target_include_directories(landsite_experiments PUBLIC ${PROJECT_SOURCE_DIR}/include
                                                PRIVATE ${PROJECT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(landsite_experiments
  PUBLIC landsite_frontend landsite_solve landsite_robust landsite_io landsite_render
         nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::CAIRO fmt::fmt Threads::Threads)
landsite_configure_target(landsite_experiments)
