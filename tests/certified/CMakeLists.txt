# The certified optimum over every heading, safety margins and ranked alternatives.
landsite_add_test(certified_tests certified_test.cpp margin_alternatives_test.cpp
                  far_from_origin_test.cpp termination_test.cpp
                  turning_centre_test.cpp lazy_relaxation_test.cpp)
target_link_libraries(certified_tests PRIVATE landsite_exact landsite_solve landsite_io)
