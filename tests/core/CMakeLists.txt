# The independent safety check (verify) against hand-made contacts and brute force.
landsite_add_test(core_test verify_test.cpp)
target_link_libraries(core_test PRIVATE landsite_core)
target_include_directories(core_test PRIVATE ${PROJECT_SOURCE_DIR}/bench)  # bench/reference/
