# Scenario invariants, the hazard spatial index and the independent safety check (verify).
add_library(landsite_core STATIC scenario.cpp verify.cpp result.cpp hazard_index.cpp methods.cpp
                          options.cpp touchdown_errors.cpp grown_scenario.cpp parallel.cpp)
target_include_directories(landsite_core PUBLIC ${PROJECT_SOURCE_DIR}/include
                                         PRIVATE ${PROJECT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)  # the worker pool (parallel.hpp)
target_link_libraries(landsite_core PUBLIC landsite_geometry PRIVATE Boost::headers Threads::Threads)
landsite_configure_target(landsite_core)
