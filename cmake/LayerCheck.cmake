# The layer check (docs/architecture.md), run as a step of the build and by the tests:
#   cmake -DROOT=<tree> -DLAYERS=<build>/framework-layers.txt -P cmake/LayerCheck.cmake
#     fails if a file of framework/<layer>/ includes a framework folder that <layer> does not
#     reach through the target graph (LAYERS: "layer: dep dep" per line, bottom-up), if the
#     framework includes materials/ or physics/, or materials/ includes physics/;
#   cmake -DMODE=doc -DDOC=docs/architecture.md -DLAYERS=... -P cmake/LayerCheck.cmake
#     fails unless DOC holds the graph verbatim between "<!-- layers -->" and "<!-- /layers -->".
cmake_minimum_required(VERSION 3.20)

file(STRINGS "${LAYERS}" lines)
set(layers "")
foreach(line IN LISTS lines)
  if(NOT line MATCHES "^([a-z]+):(.*)$")
    message(FATAL_ERROR "${LAYERS}: not a layer line: '${line}'")
  endif()
  set(layer ${CMAKE_MATCH_1})
  string(STRIP "${CMAKE_MATCH_2}" deps)
  separate_arguments(deps)
  set(reach_${layer} ${layer})
  foreach(dep IN LISTS deps)
    if(NOT dep IN_LIST layers)
      message(FATAL_ERROR "${LAYERS}: layer ${layer} depends on '${dep}', not listed below it")
    endif()
    list(APPEND reach_${layer} ${reach_${dep}})
  endforeach()
  list(REMOVE_DUPLICATES reach_${layer})
  list(APPEND layers ${layer})
endforeach()

if(MODE STREQUAL "doc")
  file(READ "${DOC}" text)
  string(REGEX MATCH "<!-- layers -->\n```\n(.*)```\n<!-- /layers -->" found "${text}")
  if(NOT found)
    message(FATAL_ERROR "${DOC}: no block between <!-- layers --> and <!-- /layers -->")
  endif()
  file(READ "${LAYERS}" built)
  if(NOT CMAKE_MATCH_1 STREQUAL built)
    message(FATAL_ERROR "${DOC}: the layer block differs from the build's graph:\n"
                        "documented:\n${CMAKE_MATCH_1}built (${LAYERS}):\n${built}")
  endif()
  return()
endif()

set(errors "")
# Appends "file: includes "what": why" to errors for each include of `file` matching `pattern`
# whose first path component after the prefix is not in `allowed`.
function(check_includes file prefix allowed why)
  file(STRINGS "${file}" includes REGEX "^#include \"${prefix}[a-z_]+/")
  foreach(inc IN LISTS includes)
    string(REGEX MATCH "^#include \"${prefix}([a-z_]+)/" _ "${inc}")
    if(NOT CMAKE_MATCH_1 IN_LIST allowed)
      file(RELATIVE_PATH rel "${ROOT}" "${file}")
      string(REGEX REPLACE "^#include " "" what "${inc}")
      set(errors "${errors}  ${rel}: includes ${what}: ${why}\n" PARENT_SCOPE)
    endif()
  endforeach()
endfunction()

foreach(layer IN LISTS layers)
  file(GLOB files "${ROOT}/framework/${layer}/*.hpp" "${ROOT}/framework/${layer}/*.cpp"
       "${ROOT}/framework/${layer}/*.ipp")
  list(JOIN reach_${layer} " " reach)
  foreach(f IN LISTS files)
    check_includes("${f}" "framework/" "${reach_${layer}}"
                   "layer ${layer} reaches only: ${reach}")
    check_includes("${f}" "" "framework" "the framework includes no materials, physics or apps")
  endforeach()
endforeach()
file(GLOB folders LIST_DIRECTORIES true "${ROOT}/framework/*")
foreach(folder IN LISTS folders)
  get_filename_component(name "${folder}" NAME)
  if(IS_DIRECTORY "${folder}" AND NOT name IN_LIST layers)
    set(errors "${errors}  framework/${name}/: a folder that is no layer of the target graph\n")
  endif()
endforeach()
file(GLOB_RECURSE files "${ROOT}/materials/*.hpp" "${ROOT}/materials/*.cpp")
foreach(f IN LISTS files)
  check_includes("${f}" "" "framework;materials" "materials include only the framework")
endforeach()
file(GLOB_RECURSE files "${ROOT}/physics/*.hpp" "${ROOT}/physics/*.cpp" "${ROOT}/physics/*.ipp")
foreach(f IN LISTS files)
  check_includes("${f}" "" "framework;materials;physics" "physics includes no apps")
endforeach()

if(errors)
  message(FATAL_ERROR "includes against the layers (docs/architecture.md):\n${errors}")
endif()
