# Google Benchmark kernels and whole solves: every bench/*.cpp goes into the one executable
# landsite_bench (a new bench/<name>_bench.cpp needs no edit here).
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT bench_sources)
  return()
endif()
add_executable(landsite_bench ${bench_sources})
# src/ for private headers (solver internals); bench/reference/ holds the brute-force references
# that a benchmark checks its answers against before timing (the tests use them too).
target_include_directories(landsite_bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(landsite_bench PRIVATE benchmark::benchmark_main landsite_io landsite_solve)

# Every library layer under src/ that exists in this tree, plus the ones named below; a layer
# that is not there yet is skipped, so the benchmarks of a layer can land with it.
set(bench_libraries landsite_miqp landsite_circle landsite_generate landsite_render)
get_property(layers DIRECTORY ${PROJECT_SOURCE_DIR}/src PROPERTY SUBDIRECTORIES)
foreach(layer ${layers})
  get_property(layer_targets DIRECTORY ${layer} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${layer_targets})
    get_target_property(type ${t} TYPE)
    if(t MATCHES "^landsite_" AND type MATCHES "^(STATIC|SHARED)_LIBRARY$")
      list(APPEND bench_libraries ${t})
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES bench_libraries)
foreach(lib ${bench_libraries})
  if(TARGET ${lib})
    target_link_libraries(landsite_bench PRIVATE ${lib})
  endif()
endforeach()

target_compile_definitions(landsite_bench PRIVATE LANDSITE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
landsite_configure_target(landsite_bench)
