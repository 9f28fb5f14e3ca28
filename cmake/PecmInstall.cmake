# The CMake package `pecm` for plugins built outside the tree (docs/plugins.md, "Building
# outside the tree"), installed by `cmake --install BUILD --prefix PREFIX`:
#   PREFIX/lib/libpecm_*.so        the framework's layers and the libraries the program needs;
#   PREFIX/bin/pecm                the program (its run path finds PREFIX/lib);
#   PREFIX/include/pecm/framework  the framework's headers ("framework/catalog/PluginApi.hpp");
#   PREFIX/lib/cmake/pecm          pecmConfig.cmake, pecmConfigVersion.cmake, pecmTargets.cmake.
# The export set pecmTargets holds the program (pecm::pecm) and the layers a plugin links:
# pecm_catalog and every pecm_* layer it links publicly (pecm::catalog, pecm::module, ...);
# pecmConfig.cmake finds their dependencies and adds pecm::framework. The build tree is exported
# too: find_package(pecm) with -Dpecm_DIR=BUILD uses the build without installing.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(pecm_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/pecm)

# The pecm_* targets reachable from `roots` through their link libraries (with PRIVATE ones,
# for the program's run-time closure) or through their link interface only.
function(pecm_link_closure out roots with_private)
  set(todo ${roots})
  set(seen "")
  while(todo)
    list(POP_FRONT todo target)
    if(target IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${target})
    get_target_property(type ${target} TYPE)
    get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
    if(with_private AND NOT type STREQUAL "INTERFACE_LIBRARY")
      get_target_property(private ${target} LINK_LIBRARIES)
      list(APPEND links ${private})
    endif()
    foreach(link IN LISTS links)
      if(link MATCHES "^pecm_[a-z_]+$" AND TARGET ${link})
        list(APPEND todo ${link})
      endif()
    endforeach()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

pecm_link_closure(pecm_exported pecm_catalog FALSE)
pecm_link_closure(pecm_program_closure pecm TRUE)
set(pecm_runtime_libraries "")
foreach(target IN LISTS pecm_program_closure)
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "SHARED_LIBRARY" AND NOT target IN_LIST pecm_exported)
    list(APPEND pecm_runtime_libraries ${target})
  endif()
endforeach()

# The installed libraries find each other beside themselves, the program in ../lib; directories
# of dependencies outside the system's (SUNDIALS or HDF5 under a prefix) stay in the run path.
file(RELATIVE_PATH pecm_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
set(pecm_installed_libraries "")
foreach(target IN LISTS pecm_exported pecm_runtime_libraries)
  string(REGEX REPLACE "^pecm_" "" name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "SHARED_LIBRARY")
    set_target_properties(${target} PROPERTIES INSTALL_RPATH "$ORIGIN"
                          INSTALL_RPATH_USE_LINK_PATH ON)
  endif()
endforeach()
set_target_properties(pecm PROPERTIES INSTALL_RPATH "$ORIGIN/${pecm_bin_to_lib}"
                      INSTALL_RPATH_USE_LINK_PATH ON)

install(TARGETS ${pecm_exported} pecm EXPORT pecmTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pecm)
install(TARGETS ${pecm_runtime_libraries} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/framework DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/pecm
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.ipp")
install(EXPORT pecmTargets NAMESPACE pecm:: DESTINATION ${pecm_cmake_dir})
export(EXPORT pecmTargets NAMESPACE pecm:: FILE ${CMAKE_BINARY_DIR}/pecmTargets.cmake)

# The dependencies the exported link interface names, found again by pecmConfig.cmake.
set(pecm_imported "")
foreach(target IN LISTS pecm_exported)
  get_target_property(links ${target} INTERFACE_LINK_LIBRARIES)
  foreach(link IN LISTS links)
    if(link MATCHES "^([A-Za-z0-9_]+)::(.+)$")
      list(APPEND pecm_imported ${link})
    endif()
  endforeach()
endforeach()
list(REMOVE_DUPLICATES pecm_imported)
set(PECM_FIND_DEPENDENCIES "")
set(pecm_boost_components "")
foreach(link IN LISTS pecm_imported)
  string(REGEX MATCH "^[A-Za-z0-9_]+" package ${link})
  if(package STREQUAL "Boost" AND NOT link STREQUAL "Boost::headers")
    string(REGEX REPLACE "^Boost::" "" component ${link})
    list(APPEND pecm_boost_components ${component})
  endif()
endforeach()
set(pecm_dependency_Eigen3 "find_dependency(Eigen3 3.4 NO_MODULE)")
set(pecm_dependency_Boost "find_dependency(Boost 1.74 COMPONENTS ${pecm_boost_components})")
set(pecm_dependency_tomlplusplus "find_dependency(tomlplusplus)")
if(PECM_WITH_MPI)
  set(pecm_dependency_HDF5 "set(HDF5_PREFER_PARALLEL TRUE)\nfind_dependency(HDF5 COMPONENTS C)")
else()
  set(pecm_dependency_HDF5 "find_dependency(HDF5 COMPONENTS C)")
endif()
set(pecm_dependency_SUNDIALS "find_dependency(SUNDIALS)")
set(pecm_dependency_OpenMP "find_dependency(OpenMP)")
set(pecm_dependency_MPI "find_dependency(MPI COMPONENTS CXX)")
set(pecm_packages "")
foreach(link IN LISTS pecm_imported)
  string(REGEX MATCH "^[A-Za-z0-9_]+" package ${link})
  if(NOT DEFINED pecm_dependency_${package})
    message(FATAL_ERROR "cmake/PecmInstall.cmake: the exported layers link ${link}; add how "
                        "pecmConfig.cmake finds package ${package}")
  endif()
  if(NOT package IN_LIST pecm_packages)
    list(APPEND pecm_packages ${package})
    string(APPEND PECM_FIND_DEPENDENCIES "${pecm_dependency_${package}}\n")
  endif()
endforeach()

set(pecm_plugin_api ${PROJECT_SOURCE_DIR}/framework/catalog/PluginApi.hpp)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${pecm_plugin_api})
file(STRINGS ${pecm_plugin_api} pecm_abi_line REGEX "kPluginAbiVersion = [0-9]+")
string(REGEX REPLACE ".*kPluginAbiVersion = ([0-9]+).*" "\\1" PECM_PLUGIN_ABI_VERSION
       "${pecm_abi_line}")

# The installed package's configuration, and the build tree's (the same text beside the build
# tree's pecmTargets.cmake).
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pecmConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/cmake-install/pecmConfig.cmake
                              INSTALL_DESTINATION ${pecm_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/pecmConfig.cmake.in
                              ${CMAKE_BINARY_DIR}/pecmConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_BINARY_DIR}
                              INSTALL_PREFIX ${CMAKE_BINARY_DIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/pecmConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/cmake-install/pecmConfig.cmake
              ${CMAKE_BINARY_DIR}/pecmConfigVersion.cmake
        DESTINATION ${pecm_cmake_dir})
