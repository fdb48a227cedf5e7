# Run by CTest (tests/install/CMakeLists.txt) in script mode; every failed check is a
# FATAL_ERROR naming what was expected.
set(work ${LANDSITE_WORK_DIR})
set(prefix ${work}/prefix)
file(REMOVE_RECURSE ${work})
file(MAKE_DIRECTORY ${work})

# run(<name> <command>...): runs a command in ${work}; fails the test unless it exits 0; the
# output is left in ${name}_out.
function(run name)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${work}
                  OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name} failed (${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(${name}_out "${out}" PARENT_SCOPE)
endfunction()

run(install ${CMAKE_COMMAND} --install ${LANDSITE_BUILD_DIR} --prefix ${prefix})

# The layout of docs/install.md. The library folder is lib, or lib/<multiarch> on Debian with
# the /usr prefix; find it through the package config.
file(GLOB_RECURSE config_files ${prefix}/*/landsite-config.cmake)
list(LENGTH config_files config_count)
if(NOT config_count EQUAL 1)
  message(FATAL_ERROR "expected one landsite-config.cmake under ${prefix}, found: ${config_files}")
endif()
get_filename_component(cmake_dir ${config_files} DIRECTORY)
get_filename_component(libdir ${cmake_dir}/../.. ABSOLUTE)
foreach(file include/landsite/solve.hpp include/landsite/io.hpp bin/landsite
             share/landsite/examples/paper_map.json share/landsite/examples/grid_map.json)
  if(NOT EXISTS ${prefix}/${file})
    message(FATAL_ERROR "not installed: ${prefix}/${file}")
  endif()
endforeach()
foreach(file cmake/landsite/landsite-config-version.cmake cmake/landsite/landsite-targets.cmake
             pkgconfig/landsite.pc liblandsite_core.a liblandsite_solve.a)
  if(NOT EXISTS ${libdir}/${file})
    message(FATAL_ERROR "not installed: ${libdir}/${file}")
  endif()
endforeach()
# The exported targets name no build or source folder (the tree can be moved) and no CGAL
# (docs/dependencies.md).
file(GLOB target_files ${cmake_dir}/landsite-targets*.cmake)
foreach(file IN LISTS target_files)
  file(READ ${file} text)
  foreach(forbidden ${LANDSITE_BUILD_DIR} CGAL)
    string(FIND "${text}" "${forbidden}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${file} names ${forbidden}")
    endif()
  endforeach()
endforeach()

# A consumer through CMake: find_package(landsite CONFIG REQUIRED), landsite::landsite.
set(example ${prefix}/share/landsite/examples/paper_map.json)
set(launcher "")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  set(launcher -DCMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER})
endif()
run(consumer_configure ${CMAKE_COMMAND} -S ${LANDSITE_CONSUMER_SOURCE} -B ${work}/consumer
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} ${launcher})
run(consumer_build ${CMAKE_COMMAND} --build ${work}/consumer)
run(consumer ${work}/consumer/landsite_consumer ${example} ${work}/consumer.svg)
if(NOT consumer_out MATCHES "\"status\":\"optimal\"" OR NOT EXISTS ${work}/consumer.svg)
  message(FATAL_ERROR "the CMake consumer did not solve the example:\n${consumer_out}")
endif()

# The same consumer through pkg-config.
find_program(pkg_config pkg-config REQUIRED)
set(ENV{PKG_CONFIG_PATH} ${libdir}/pkgconfig)
run(pkg_flags ${pkg_config} --cflags --libs landsite)
separate_arguments(flags UNIX_COMMAND "${pkg_flags_out}")
run(pkg_build ${CMAKE_CXX_COMPILER} -O1 ${LANDSITE_CONSUMER_SOURCE}/main.cpp -o
    ${work}/pkg_consumer ${flags})
run(pkg_consumer ${work}/pkg_consumer ${example} ${work}/pkg_consumer.svg)
# Equal records but for the solve's wall time.
foreach(out consumer_out pkg_consumer_out)
  string(REGEX REPLACE "\"time_ms\":[^,}]*" "" ${out}_untimed "${${out}}")
endforeach()
if(NOT pkg_consumer_out_untimed STREQUAL consumer_out_untimed)
  message(FATAL_ERROR "pkg-config consumer differs:\n${pkg_consumer_out}\nvs\n${consumer_out}")
endif()

# The installed command line: --version names the version and the commit; `solve` with no
# scenario reads the installed example, not the source tree's (the installed copy is given
# another target, which the record must show).
run(version ${prefix}/bin/landsite --version)
if(NOT version_out MATCHES "^landsite ${LANDSITE_VERSION} \\(commit [^)]+\\)\n$")
  message(FATAL_ERROR "landsite --version printed: ${version_out}")
endif()
file(READ ${example} text)
string(REGEX REPLACE "\"target\": *\\[[^]]*\\]" "\"target\": [7.25, 8.5]" text "${text}")
file(WRITE ${example} "${text}")
run(installed_solve ${prefix}/bin/landsite solve --json)
if(NOT installed_solve_out MATCHES "^{\"target\":\\[7.25,8.5\\],.*\"status\":\"optimal\"")
  message(FATAL_ERROR "installed `landsite solve` did not solve the installed example:\n"
                      "${installed_solve_out}")
endif()
message(STATUS "install test passed: ${prefix}")
