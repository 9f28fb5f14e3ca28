# A plugin project outside pecm's source tree (docs/plugins.md): builds plugin sources against
# an installed pecm (find_package(pecm): its headers and pecm::framework, the catalog layer
# plugins register into, which loads the layers below it), without changing it.
# tests/plugins_out_of_tree.sh builds the two example plugins with it.
#
#   cmake -S DIR -B DIR/build -DCMAKE_PREFIX_PATH=/path/to/prefix   # where pecm is installed,
#         -DPLUGIN_SOURCES="MyEos.cpp;MyModule.cpp"                 # or -Dpecm_DIR=/pecm/build
#   cmake --build DIR/build       # one lib<name>.so per source file, in DIR/build
cmake_minimum_required(VERSION 3.20)
project(pecm_user_plugins CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(PLUGIN_SOURCES "" CACHE STRING "plugin sources, one shared library each")
if(NOT PLUGIN_SOURCES)
  message(FATAL_ERROR "give the plugin sources: -DPLUGIN_SOURCES=\"MyEos.cpp;MyModule.cpp\"")
endif()

find_package(pecm REQUIRED)
message(STATUS "pecm ${pecm_VERSION} (plugin ABI ${pecm_PLUGIN_ABI_VERSION}) from ${pecm_DIR}")

foreach(source IN LISTS PLUGIN_SOURCES)
  get_filename_component(name "${source}" NAME_WE)
  add_library(${name} MODULE "${source}")
  target_link_libraries(${name} PRIVATE pecm::framework)
endforeach()
