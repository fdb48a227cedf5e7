# `landsite serve`: the request handling (Service, testable without sockets), its HTTP binding
# (cpp-httplib) and the page of web/, compiled in.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)  # GLOBAL: tests link it too

file(GLOB landsite_web_files CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/web/*.html ${PROJECT_SOURCE_DIR}/web/*.js ${PROJECT_SOURCE_DIR}/web/*.css)
set(landsite_web_cpp ${CMAKE_CURRENT_BINARY_DIR}/web_assets.cpp)
add_custom_command(
  OUTPUT ${landsite_web_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${landsite_web_cpp} "-DINPUTS=${landsite_web_files}"
          -DBASE=${PROJECT_SOURCE_DIR}/web -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${landsite_web_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding web/ into the server"
  VERBATIM)

add_library(landsite_server STATIC request.cpp service.cpp request_head.cpp connection.cpp http_server.cpp ${landsite_web_cpp})
target_include_directories(landsite_server PUBLIC ${PROJECT_SOURCE_DIR}/include
                                           PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_server
  PUBLIC landsite_frontend landsite_io landsite_solve
  PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json fmt::fmt)
landsite_configure_target(landsite_server)
