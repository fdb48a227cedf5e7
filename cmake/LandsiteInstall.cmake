# Installation: `cmake --install <build> --prefix P` lays out
#   P/include/landsite/              the public headers
#   P/lib/liblandsite_*.a            the library layers the public headers need
#   P/lib/cmake/landsite/            landsite-config.cmake, its version file, the exported targets
#   P/lib/pkgconfig/landsite.pc      the same library for pkg-config
#   P/bin/landsite                   the command line
#   P/share/landsite/examples/       the bundled scenarios (the command line's default scenario)
# A consumer writes find_package(landsite CONFIG REQUIRED) and links landsite::landsite, an
# INTERFACE target that brings the whole public library (docs/install.md).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The public library: what include/landsite/ declares is defined in these targets and in every
# landsite_ library they link, found by walking the link graph so that a layer added later is
# installed without a change here.
# Every public header's library: files, pictures, the Planner, the front end (which reads GIS
# layers), the terrain chain with its rasters and the boulder-field generator.
set(landsite_public_roots landsite_frontend landsite_io landsite_render landsite_solve
                          landsite_raster landsite_generate)

# landsite_link_closure(<out> <targets>...): <targets> and the landsite_ libraries they reach,
# each before every library it links (the order a static link line needs).
function(landsite_link_closure out)
  set(order "")
  foreach(root IN LISTS ARGN)
    _landsite_visit(${root})
  endforeach()
  set(${out} ${order} PARENT_SCOPE)
endfunction()
# Depth first; a library goes in front once everything it links is in (reverse post-order).
function(_landsite_visit target)
  if(target IN_LIST order)
    return()
  endif()
  get_target_property(deps ${target} LINK_LIBRARIES)
  if(deps)
    foreach(dep IN LISTS deps)
      if(TARGET ${dep} AND dep MATCHES "^landsite_")
        _landsite_visit(${dep})
      endif()
    endforeach()
  endif()
  if(NOT target IN_LIST order)
    list(PREPEND order ${target})
  endif()
  set(order ${order} PARENT_SCOPE)
endfunction()
landsite_link_closure(landsite_installed_libraries ${landsite_public_roots})

# The layers name the header folder by its source path (target_include_directories(... PUBLIC
# ${PROJECT_SOURCE_DIR}/include)); an installed target must name the installed folder instead.
# Rewritten here, in the one place that knows the installed layout.
foreach(lib IN LISTS landsite_installed_libraries)
  get_target_property(dirs ${lib} INTERFACE_INCLUDE_DIRECTORIES)
  if(dirs)
    list(TRANSFORM dirs REPLACE "^(${PROJECT_SOURCE_DIR}/include)$"
                                "$<BUILD_INTERFACE:\\1>;$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
    set_target_properties(${lib} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${dirs}")
  endif()
  # landsite_core is exported as landsite::core.
  string(REGEX REPLACE "^landsite_" "" export_name ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${export_name})
endforeach()

# landsite::landsite: the whole public library in one name, in the build tree as installed.
add_library(landsite_library INTERFACE)
target_link_libraries(landsite_library INTERFACE ${landsite_public_roots})
# The public headers are C++20.
target_compile_features(landsite_library INTERFACE cxx_std_20)
set_target_properties(landsite_library PROPERTIES EXPORT_NAME landsite)
add_library(landsite::landsite ALIAS landsite_library)

# The library and the command line link no GPL-only code (docs/dependencies.md): CGAL is used by
# tests only, as an independent reference. Checked on the link graph at configure time.
function(landsite_check_no_cgal target)
  landsite_link_closure(closure ${target})
  foreach(lib IN LISTS closure)
    get_target_property(deps ${lib} LINK_LIBRARIES)
    foreach(dep IN LISTS deps)
      if(dep MATCHES "CGAL")
        message(FATAL_ERROR "landsite: ${lib} (linked by ${target}) links ${dep}: the library "
                            "and the command line must not link CGAL (docs/dependencies.md)")
      endif()
    endforeach()
  endforeach()
endfunction()
landsite_check_no_cgal(landsite)
landsite_check_no_cgal(landsite_library)

install(TARGETS ${landsite_installed_libraries} landsite_library
        EXPORT landsite-targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS landsite RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/landsite
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/examples/
        DESTINATION ${CMAKE_INSTALL_DATADIR}/landsite/examples)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/landsite
        OPTIONAL)

set(landsite_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/landsite)
install(EXPORT landsite-targets NAMESPACE landsite:: DESTINATION ${landsite_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/landsite-config.cmake.in
                              ${PROJECT_BINARY_DIR}/landsite-config.cmake
                              INSTALL_DESTINATION ${landsite_cmake_dir})
# 0.x: a minor version may change the interface, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/landsite-config-version.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/landsite-config.cmake
              ${PROJECT_BINARY_DIR}/landsite-config-version.cmake
        DESTINATION ${landsite_cmake_dir})

# pkg-config: the static libraries in link order, then the shared libraries they need ({fmt},
# cairo, GEOS, GDAL; Eigen, Boost and nlohmann_json are header-only and used inside the libraries only).
# The prefix is found from the .pc file's own place (${pcfiledir}), so the tree can be
# installed under any --prefix.
set(landsite_pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH landsite_pc_to_prefix /prefix/${landsite_pc_dir} /prefix)
string(REGEX REPLACE "/$" "" landsite_pc_to_prefix "${landsite_pc_to_prefix}")
set(landsite_pc_libs "")
foreach(lib IN LISTS landsite_installed_libraries)
  string(APPEND landsite_pc_libs " -l${lib}")
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/cmake/landsite.pc.in ${PROJECT_BINARY_DIR}/landsite.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/landsite.pc DESTINATION ${landsite_pc_dir})
