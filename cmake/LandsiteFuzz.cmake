# libFuzzer harnesses (tests/fuzz/), with -DLANDSITE_FUZZ=ON and clang
# (-DCMAKE_CXX_COMPILER=clang++; Debian: clang, libfuzzer-14-dev). Every landsite target of such
# a build carries the fuzzer's coverage instrumentation and AddressSanitizer + UBSan
# (landsite_configure_target), so the harnesses see inside the readers and solvers. Build only
# what `landsite_fuzzers` needs: `make fuzz` and `make test` do (a separate build folder).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "LANDSITE_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()

set(landsite_fuzz_dir ${PROJECT_SOURCE_DIR}/tests/fuzz)
add_custom_target(landsite_fuzzers)

# landsite_add_fuzzer(<name> <libraries>...): tests/fuzz/<name>.cpp as a libFuzzer binary, run
# on the seed corpus tests/fuzz/corpus/<name>/.
function(landsite_add_fuzzer name)
  add_executable(${name} ${landsite_fuzz_dir}/${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${landsite_fuzz_dir})
  target_link_libraries(${name} PRIVATE ${ARGN})
  landsite_configure_target(${name})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(landsite_fuzzers ${name})
endfunction()

landsite_add_fuzzer(fuzz_scenario_reader landsite_io)
landsite_add_fuzzer(fuzz_targets_reader landsite_io)
landsite_add_fuzzer(fuzz_solver landsite_solve)
landsite_add_fuzzer(fuzz_geojson_reader landsite_io)
landsite_add_fuzzer(fuzz_raster_reader landsite_raster)
landsite_add_fuzzer(fuzz_request_parser landsite_server nlohmann_json::nlohmann_json)
