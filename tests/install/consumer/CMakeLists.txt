# A project that uses an installed landsite, as a user would write it (docs/install.md).
cmake_minimum_required(VERSION 3.25)
project(landsite_consumer LANGUAGES CXX)

find_package(landsite 0.1 CONFIG REQUIRED)
add_executable(landsite_consumer main.cpp)
target_link_libraries(landsite_consumer PRIVATE landsite::landsite)
