# The Planner and the option layer: the method table against the solvers, the option rules,
# ranked alternatives for every method, the deadline, no allocation in a warm solve.
landsite_add_test(solve_tests method_table_test.cpp planner_test.cpp)
target_link_libraries(solve_tests PRIVATE landsite_solve)
