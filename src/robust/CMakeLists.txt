# Landing errors (docs/certificate.md "Robust poses"): the conservative model that turns error
# bounds into a scenario every method solves, the bounds that guarantee a probability, and the
# Monte Carlo probability of a safe touchdown. Between core and solve.
add_library(landsite_robust STATIC model.cpp probability.cpp assess.cpp)
target_include_directories(landsite_robust PUBLIC ${PROJECT_SOURCE_DIR}/include
                                           PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_robust PUBLIC landsite_core)
landsite_configure_target(landsite_robust)
