# Pictures: files written atomically, read back and checked pixel by pixel.
landsite_add_test(render_test render_test.cpp)
target_link_libraries(render_test PRIVATE landsite_render PkgConfig::CAIRO)
