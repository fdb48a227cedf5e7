# The front-end layer (docs/design.md "Front ends"): what the command line, the server, the
# Python module and campaign plans share: reading scenarios, applying options, records, the pool
# of planners.
add_library(landsite_frontend STATIC frontend.cpp)
target_include_directories(landsite_frontend PUBLIC ${PROJECT_SOURCE_DIR}/include
                                             PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_frontend PUBLIC landsite_solve landsite_io landsite_gis
                                        PRIVATE nlohmann_json::nlohmann_json)
landsite_configure_target(landsite_frontend)
