# The Python module `landsite`: pybind11 bindings over the public headers, one translation unit.
# Built when pybind11 and a Python interpreter with its headers are found (Debian: pybind11-dev,
# python3-dev); skipped with a message otherwise, so that the C++ build never depends on Python.

# ON by default: the module is built whenever its dependencies are found, and skipped with a
# message when they are not (so the cache never remembers a "not found" as OFF).
option(LANDSITE_BUILD_PYTHON "Build the Python module when pybind11 and Python are found" ON)
if(NOT LANDSITE_BUILD_PYTHON)
  message(STATUS "landsite: Python module off (LANDSITE_BUILD_PYTHON=OFF)")
  return()
endif()
if(LANDSITE_SANITIZE)
  # An instrumented extension module cannot be loaded into an uninstrumented interpreter
  # without preloading the sanitizer runtime; the sanitizer builds check the C++ code alone.
  message(STATUS "landsite: Python module skipped in the sanitizer build (LANDSITE_SANITIZE)")
  return()
endif()

# numpy is a run-time need of the module (Planner.solve_many returns arrays; Debian:
# python3-numpy). Unless told which interpreter (-DPython_EXECUTABLE=...), take the first python3
# on PATH that imports numpy, passing over one without it (a version manager's default).
if(NOT Python_EXECUTABLE)
  string(REPLACE ":" ";" landsite_path_dirs "$ENV{PATH}")
  foreach(dir IN LISTS landsite_path_dirs)
    if(dir AND EXISTS "${dir}/python3")
      execute_process(COMMAND "${dir}/python3" -c "import numpy" RESULT_VARIABLE numpy_rc
                      OUTPUT_QUIET ERROR_QUIET)
      if(numpy_rc EQUAL 0)
        set(Python_EXECUTABLE "${dir}/python3" CACHE FILEPATH "The Python of the module")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python 3.8 QUIET COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  # pybind11's config uses the Python found above (its FindPython mode) instead of searching
  # again with the deprecated FindPythonLibs.
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "landsite: Python module skipped: pybind11 or the Python interpreter and "
                 "headers not found (Debian: apt-get install pybind11-dev python3-dev)")
  return()
endif()
message(STATUS "landsite: Python module for ${Python_EXECUTABLE} (${Python_VERSION}), "
               "pybind11 ${pybind11_VERSION}")

# NO_EXTRAS: no link-time optimisation and no strip, which would only lengthen the link of one
# translation unit over static libraries compiled without LTO. Hidden visibility (pybind11's
# advice, so that two extension modules never resolve each other's symbols) is set below.
pybind11_add_module(landsite_python MODULE NO_EXTRAS landsite_module.cpp)
# The target is not called `landsite` (that is the command line); the file is, so that
# `import landsite` finds it.
set_target_properties(landsite_python PROPERTIES
  OUTPUT_NAME landsite
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(landsite_python PRIVATE landsite_frontend landsite_io landsite_render
                                              landsite_solve)
target_link_libraries(landsite_python PRIVATE landsite_raster landsite_generate)
target_compile_definitions(landsite_python PRIVATE LANDSITE_VERSION="${PROJECT_VERSION}")
landsite_configure_target(landsite_python)

# The static libraries are linked into a shared object, so their code must be position
# independent. GCC's default PIE code is not enough: it reaches objects such as the function-
# local statics of inline library templates (std::to_chars' digit table) by PC-relative
# relocations that a shared object cannot hold (ld: "recompile with -fPIC"). So every landsite_
# static library the module links is built as PIC, in builds with the module only; and with
# -fno-semantic-interposition, so that GCC still inlines and calls our own functions directly as
# it does in PIE code (nothing ever interposes them), for the command line and benchmarks too.
function(landsite_python_make_pic target)
  get_target_property(type ${target} TYPE)
  get_target_property(done ${target} LANDSITE_PYTHON_PIC)
  if(NOT type STREQUAL "STATIC_LIBRARY" OR done)
    return()
  endif()
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON LANDSITE_PYTHON_PIC ON)
  target_compile_options(${target} PRIVATE -fno-semantic-interposition)
  get_target_property(deps ${target} LINK_LIBRARIES)
  foreach(dep IN LISTS deps)
    if(TARGET ${dep} AND dep MATCHES "^landsite_")
      landsite_python_make_pic(${dep})
    endif()
  endforeach()
endfunction()
foreach(lib landsite_frontend landsite_io landsite_render landsite_solve landsite_raster
            landsite_generate)
  landsite_python_make_pic(${lib})
endforeach()
# Symbols of the static libraries stay inside the module: no clash with another extension module
# that links its own copy of a library.
target_link_options(landsite_python PRIVATE "LINKER:--exclude-libs,ALL")

if(LANDSITE_BUILD_TESTS)
  # The interpreter itself, not a launcher in front of it (a pyenv shim picks its Python from
  # the working folder, which could differ from the one the module was built for).
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import sys; print(sys.executable)"
                  OUTPUT_VARIABLE landsite_python_interpreter OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE landsite_python_rc)
  if(NOT landsite_python_rc EQUAL 0 OR NOT EXISTS "${landsite_python_interpreter}")
    set(landsite_python_interpreter ${Python_EXECUTABLE})
  endif()
  # unittest from the standard library only. PYTHONPATH points at the module's build folder;
  # the command line runs through subprocess for the cross-check of its records. test_arrays:
  # points as numpy arrays and Planner.solve_many.
  add_test(NAME python_landsite
           COMMAND ${landsite_python_interpreter} -m unittest -v test_landsite test_arrays
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_landsite PROPERTIES
    ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:landsite_python>;PYTHONDONTWRITEBYTECODE=1;LANDSITE_SOURCE_DIR=${PROJECT_SOURCE_DIR};LANDSITE_CLI=$<TARGET_FILE:landsite>"
    TIMEOUT 300)
  # pip install --no-build-isolation . into a virtual environment; setup.py reuses this build
  # folder (LANDSITE_CMAKE_BUILD_DIR), so the module is not compiled again.
  add_test(NAME python_pip_install
           COMMAND ${landsite_python_interpreter} -m unittest -v test_pip_install
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_pip_install PROPERTIES
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;LANDSITE_SOURCE_DIR=${PROJECT_SOURCE_DIR};LANDSITE_CMAKE_BUILD_DIR=${PROJECT_BINARY_DIR}"
    TIMEOUT 600)
endif()
