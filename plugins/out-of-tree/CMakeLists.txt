# A plugin project outside pecm's source tree (docs/plugins.md): builds plugin sources against
# a pecm source tree (its headers) and a build of it (lib/libpecm_catalog.so, the layer plugins
# register into, which loads the layers below it), without changing
# either. tests/plugins_out_of_tree.sh builds the two example plugins with it.
#
#   cmake -S DIR -B DIR/build -DPECM_SOURCE_DIR=/path/to/pecm -DPECM_BUILD_DIR=/path/to/pecm/build
#         -DPLUGIN_SOURCES="MyEos.cpp;MyModule.cpp"
#   cmake --build DIR/build       # one lib<name>.so per source file, in DIR/build
cmake_minimum_required(VERSION 3.20)
project(pecm_user_plugins CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(PECM_SOURCE_DIR "" CACHE PATH "the pecm source tree")
set(PECM_BUILD_DIR "" CACHE PATH "the pecm build directory (holding lib/libpecm_catalog.so)")
set(PLUGIN_SOURCES "" CACHE STRING "plugin sources, one shared library each")
if(NOT EXISTS "${PECM_BUILD_DIR}/lib/libpecm_catalog.so")
  message(FATAL_ERROR "PECM_BUILD_DIR=${PECM_BUILD_DIR} holds no lib/libpecm_catalog.so")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem)
find_package(tomlplusplus REQUIRED)

# pecm's framework as the plugins see it: its headers, its library and the definitions its
# headers are compiled with.
add_library(pecm_framework SHARED IMPORTED)
set_target_properties(pecm_framework PROPERTIES
  IMPORTED_LOCATION "${PECM_BUILD_DIR}/lib/libpecm_catalog.so"
  INTERFACE_INCLUDE_DIRECTORIES "${PECM_SOURCE_DIR}"
  INTERFACE_COMPILE_DEFINITIONS "TOML_HEADER_ONLY=0;TOML_SHARED_LIB=1;BOOST_DLL_USE_STD_FS")
target_link_libraries(pecm_framework INTERFACE Eigen3::Eigen Boost::filesystem
                      tomlplusplus::tomlplusplus)

foreach(source IN LISTS PLUGIN_SOURCES)
  get_filename_component(name "${source}" NAME_WE)
  add_library(${name} MODULE "${source}")
  target_link_libraries(${name} PRIVATE pecm_framework)
endforeach()
