# The layering rule of docs/design.md "Layers", checked when the build is configured: a file of a
# layer under src/ may include the private headers ("layer/file.hpp") of its own folder and of the
# layers its target links, directly or through them, and no other. Every library target's src/
# include path is PRIVATE, so the headers of a layer above cannot leak through a target's
# interface either. A violation stops the configuration, so such a layer does not build.
# The public headers of a layer above core count too: landsite/solve.hpp, say, only in the
# Planner's layer and above. Needs landsite_link_closure (LandsiteInstall.cmake).

# The target that defines each public header above core (the others are core's and geometry's,
# which every layer links).
set(landsite_public_header_targets
    solve=landsite_solve frontend=landsite_frontend gis=landsite_gis raster=landsite_raster
    render=landsite_render robust=landsite_robust terrain=landsite_terrain io=landsite_io
    generate=landsite_generate)

# The targets of the public headers that `file` includes (landsite_public_header_targets).
function(_landsite_included_public file out)
  file(STRINGS ${file} lines REGEX "^#include \"landsite/[a-z_]+\\.hpp\"")
  set(targets "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^#include \"landsite/([a-z_]+)\\.hpp\".*$" "\\1" name "${line}")
    foreach(pair IN LISTS landsite_public_header_targets)
      if(pair MATCHES "^${name}=(.*)$")
        list(APPEND targets ${CMAKE_MATCH_1})
      endif()
    endforeach()
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

# The targets defined in each folder under src/, as landsite_layer_targets_<folder>.
function(_landsite_layer_targets folders)
  foreach(folder IN LISTS folders)
    get_property(targets DIRECTORY ${PROJECT_SOURCE_DIR}/src/${folder} PROPERTY BUILDSYSTEM_TARGETS)
    set(landsite_layer_targets_${folder} ${targets} PARENT_SCOPE)
  endforeach()
endfunction()

# The folders under src/ whose private headers `file` includes.
function(_landsite_included_layers file out)
  file(STRINGS ${file} lines REGEX "^#include \"[a-z_]+/[a-z_0-9]+\\.hpp\"")
  set(layers "")
  foreach(line IN LISTS lines)
    string(REGEX REPLACE "^#include \"([a-z_]+)/.*$" "\\1" layer "${line}")
    if(NOT layer STREQUAL "landsite")
      list(APPEND layers ${layer})
    endif()
  endforeach()
  list(REMOVE_DUPLICATES layers)
  set(${out} ${layers} PARENT_SCOPE)
endfunction()

function(landsite_check_layer_includes)
  file(GLOB entries RELATIVE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/src/*)
  set(folders "")
  foreach(entry IN LISTS entries)
    if(IS_DIRECTORY ${PROJECT_SOURCE_DIR}/src/${entry})
      list(APPEND folders ${entry})
    endif()
  endforeach()
  _landsite_layer_targets("${folders}")
  foreach(folder IN LISTS folders)
    foreach(target IN LISTS landsite_layer_targets_${folder})
      get_target_property(type ${target} TYPE)
      if(NOT type STREQUAL "STATIC_LIBRARY")
        continue()
      endif()
      landsite_link_closure(closure ${target})
      get_target_property(sources ${target} SOURCES)
      foreach(source IN LISTS sources)
        if(NOT IS_ABSOLUTE ${source})
          set(source ${PROJECT_SOURCE_DIR}/src/${folder}/${source})
        endif()
        if(NOT source MATCHES "^${PROJECT_SOURCE_DIR}/src/" OR NOT EXISTS ${source})
          continue()  # generated files (the server's embedded page)
        endif()
        # The source and its header, which its users include.
        string(REGEX REPLACE "\\.cpp$" ".hpp" header ${source})
        set(files ${source})
        if(EXISTS ${header})
          list(APPEND files ${header})
        endif()
        foreach(file IN LISTS files)
          _landsite_included_public(${file} publics)
          foreach(public IN LISTS publics)
            if(NOT public IN_LIST closure)
              file(RELATIVE_PATH shown ${PROJECT_SOURCE_DIR} ${file})
              message(FATAL_ERROR "${shown} (${target}) includes the public header of ${public}, "
                                  "a layer ${target} does not link (docs/design.md \"Layers\")")
            endif()
          endforeach()
          _landsite_included_layers(${file} layers)
          foreach(layer IN LISTS layers)
            if(layer STREQUAL folder)
              continue()
            endif()
            set(linked FALSE)
            foreach(candidate IN LISTS landsite_layer_targets_${layer})
              if(candidate IN_LIST closure)
                set(linked TRUE)
              endif()
            endforeach()
            if(NOT linked)
              file(RELATIVE_PATH shown ${PROJECT_SOURCE_DIR} ${file})
              message(FATAL_ERROR "${shown} (${target}) includes a header of src/${layer}/, a "
                                  "layer ${target} does not link (docs/design.md \"Layers\")")
            endif()
          endforeach()
        endforeach()
      endforeach()
    endforeach()
  endforeach()
endfunction()
landsite_check_layer_includes()
