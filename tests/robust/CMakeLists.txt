# Landing errors: the conservative model against dense sampling, the probabilities against
# closed forms and plain counting, the guarantee, and the command line's bad input.
landsite_add_test(robust_tests model_test.cpp probability_test.cpp solve_test.cpp)
target_link_libraries(robust_tests PRIVATE landsite_robust landsite_solve landsite_io)

landsite_add_test(robust_cli_tests cli_robust_test.cpp)
target_link_libraries(robust_cli_tests PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
