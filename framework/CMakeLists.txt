# The framework's layers (docs/architecture.md), from the ground up. Each folder is a library
# target that links only the layers it names; CMake refuses a cycle among them, the linker
# (-Wl,--no-undefined) a call against the direction, and the pecm_layer_check step of the
# build (cmake/LayerCheck.cmake) an #include of a layer the folder does not reach.
#
# pecm_layer(NAME [SOURCES ...] [DEPENDS layer ...] [PUBLIC_LIBS ...] [PRIVATE_LIBS ...]
#            [PCH header ...])   PCH: headers precompiled for the layer's sources
function(pecm_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;DEPENDS;PUBLIC_LIBS;PRIVATE_LIBS;PCH")
  set(target pecm_${name})
  if(arg_SOURCES)
    add_library(${target} SHARED ${arg_SOURCES})
    set(scope PUBLIC)
    target_link_libraries(${target} PRIVATE pecm_warnings ${arg_PRIVATE_LIBS})
    # Sanitized builds leave the sanitizer runtime to the executable (clang's shared objects
    # do not link it), so only the plain builds check for undefined symbols.
    if(NOT PECM_SANITIZE AND NOT PECM_FUZZ)
      target_link_options(${target} PRIVATE -Wl,--no-undefined)
    endif()
    if(arg_PCH)
      target_precompile_headers(${target} PRIVATE ${arg_PCH})
    endif()
  else()
    add_library(${target} INTERFACE)
    set(scope INTERFACE)
  endif()
  # The source tree in the build; an installed package gives its own include directory
  # (cmake/PecmInstall.cmake).
  target_include_directories(${target} ${scope} $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
  foreach(dep IN LISTS arg_DEPENDS)
    if(NOT TARGET pecm_${dep})
      message(FATAL_ERROR "layer ${name}: depends on '${dep}', which is not defined below it")
    endif()
    target_link_libraries(${target} ${scope} pecm_${dep})
  endforeach()
  target_link_libraries(${target} ${scope} ${arg_PUBLIC_LIBS})
  set_property(GLOBAL APPEND PROPERTY PECM_LAYERS ${name})
endfunction()

# Headers parsed once per layer (precompiled) instead of in each of its sources, in the layers
# with enough sources to pay for the precompiled header (about 7 s to build): toml++ behind
# SceneNode, Boost.DLL behind the catalog, Eigen.
set(pecm_pch_exact ${PROJECT_SOURCE_DIR}/framework/core/SubstantialMatter.hpp
    ${PROJECT_SOURCE_DIR}/framework/scene/SceneNode.hpp)
set(pecm_pch_run <Eigen/Dense> ${PROJECT_SOURCE_DIR}/framework/run/Simulation.hpp)

set(pecm_openmp "")
if(PECM_WITH_OPENMP)
  set(pecm_openmp OpenMP::OpenMP_CXX)
endif()

set(pecm_mpi "")
set(pecm_mpi_vector "")
set(pecm_zoltan "")
if(PECM_WITH_MPI)
  set(pecm_mpi MPI::MPI_CXX)
  set(pecm_mpi_vector SUNDIALS::nvecparallel_shared)
  set(pecm_zoltan ${Zoltan_LIBRARIES})
endif()

pecm_layer(base PUBLIC_LIBS Eigen3::Eigen ${pecm_openmp} ${pecm_mpi})
if(PECM_WITH_MPI)
  # In the interface, so that plugins built against an installed pecm see the same headers.
  target_compile_definitions(pecm_base INTERFACE PECM_WITH_MPI=1)
endif()
pecm_layer(kernels DEPENDS base SOURCES kernels/Kernels.cpp)
pecm_layer(io DEPENDS base PUBLIC_LIBS HDF5::HDF5
  SOURCES io/Hdf5Reader.cpp io/Hdf5Writer.cpp io/XdmfWriter.cpp)
pecm_layer(scene DEPENDS base kernels PUBLIC_LIBS tomlplusplus::tomlplusplus
  SOURCES scene/KeyReference.cpp scene/Scene.cpp scene/SceneDocument.cpp scene/SceneNode.cpp
          scene/SceneKeys.cpp scene/TomlSafety.cpp)
pecm_layer(core DEPENDS base scene
  SOURCES core/EosConsistency.cpp core/ModularizingFactors.cpp core/Shape.cpp
          core/SubstantialMatter.cpp)
pecm_layer(exact DEPENDS core PCH ${pecm_pch_exact}
  SOURCES exact/ChapmanJouguet.cpp exact/ExactRiemannSolver.cpp exact/Hugoniot.cpp
          exact/Isentrope.cpp exact/RadialProblem.cpp exact/RiemannProblem.cpp
          exact/SedovSolution.cpp)
pecm_layer(neighbors DEPENDS base SOURCES neighbors/NeighborList.cpp)
pecm_layer(diagnostics DEPENDS exact io neighbors
  SOURCES diagnostics/ErrorMetrics.cpp diagnostics/InterfaceGap.cpp diagnostics/RadialMetrics.cpp)
pecm_layer(time DEPENDS base scene
  PUBLIC_LIBS SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared ${pecm_mpi_vector}
  SOURCES time/ArkodeIntegrator.cpp time/ButcherTables.cpp time/LeapfrogIntegrator.cpp time/BinnedLeapfrogIntegrator.cpp
          time/ParallelVectorOps.cpp)
pecm_layer(module DEPENDS core kernels neighbors SOURCES module/Fields.cpp)
pecm_layer(catalog DEPENDS module PUBLIC_LIBS Boost::filesystem ${CMAKE_DL_LIBS}
  SOURCES catalog/Catalog.cpp catalog/EosModule.cpp catalog/FrameworkBuiltins.cpp)
target_compile_definitions(pecm_catalog PUBLIC BOOST_DLL_USE_STD_FS)
pecm_layer(run DEPENDS catalog diagnostics time PCH ${pecm_pch_run} PRIVATE_LIBS ${pecm_zoltan}
  SOURCES run/Decomposition.cpp run/HaloExchange.cpp run/Lattice.cpp run/Restart.cpp run/RunGuards.cpp run/RunOutput.cpp run/Scheduler.cpp
          run/Simulation.cpp run/SimulationModules.cpp run/SimulationParticles.cpp
          run/SimulationRun.cpp run/SimulationSummation.cpp run/SimulationSubsets.cpp
          run/SimulationDistributed.cpp run/SimulationBlocks.cpp run/SimulationOutput.cpp
          run/Plausibility.cpp run/Provenance.cpp run/Version.cpp)

if(PECM_WITH_MPI)
  target_include_directories(pecm_run SYSTEM PRIVATE ${Zoltan_INCLUDE_DIRS})
endif()

# The program's version (the commit) and build flags, rewritten at every build when they
# change: only run/Version.cpp includes them.
set(pecm_version_file ${CMAKE_BINARY_DIR}/generated/PecmVersion.inc)
string(TOUPPER "${CMAKE_BUILD_TYPE}" pecm_build_type)
set(pecm_flags "${CMAKE_BUILD_TYPE} ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${pecm_build_type}}")
string(STRIP "${pecm_flags}" pecm_flags)
add_custom_target(pecm_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          "-DFLAGS=${pecm_flags}" -DOUT=${pecm_version_file}
          -P ${PROJECT_SOURCE_DIR}/cmake/PecmVersion.cmake
  BYPRODUCTS ${pecm_version_file}
  COMMENT "Recording the program version")
add_dependencies(pecm_run pecm_version)
target_include_directories(pecm_run PRIVATE ${CMAKE_BINARY_DIR}/generated)
set_source_files_properties(run/Version.cpp PROPERTIES OBJECT_DEPENDS ${pecm_version_file})

# The whole framework, for materials, physics, plugins and tests.
add_library(pecm_framework INTERFACE)
target_link_libraries(pecm_framework INTERFACE pecm_run)

# The layer graph as the targets hold it (bottom-up, direct dependencies), for the include check
# and for the diagram of docs/architecture.md (test Layers.DocumentedGraphIsTheBuilt).
get_property(pecm_layers GLOBAL PROPERTY PECM_LAYERS)
set(graph "")
foreach(layer IN LISTS pecm_layers)
  get_target_property(type pecm_${layer} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(links pecm_${layer} INTERFACE_LINK_LIBRARIES)
  else()
    get_target_property(links pecm_${layer} LINK_LIBRARIES)
  endif()
  set(deps "")
  foreach(link IN LISTS links)
    if(link MATCHES "^pecm_(.+)$" AND NOT link STREQUAL "pecm_warnings")
      list(APPEND deps ${CMAKE_MATCH_1})
    endif()
  endforeach()
  list(JOIN deps " " deps)
  string(APPEND graph "${layer}: ${deps}\n")
endforeach()
set(PECM_LAYER_GRAPH ${CMAKE_BINARY_DIR}/framework-layers.txt CACHE INTERNAL "")
file(WRITE ${PECM_LAYER_GRAPH} "${graph}")

file(GLOB_RECURSE pecm_checked_sources CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/framework/*.hpp ${PROJECT_SOURCE_DIR}/framework/*.cpp
     ${PROJECT_SOURCE_DIR}/framework/*.ipp ${PROJECT_SOURCE_DIR}/materials/*.hpp
     ${PROJECT_SOURCE_DIR}/materials/*.cpp ${PROJECT_SOURCE_DIR}/physics/*.hpp
     ${PROJECT_SOURCE_DIR}/physics/*.cpp ${PROJECT_SOURCE_DIR}/physics/*.ipp)
add_custom_command(
  OUTPUT ${CMAKE_BINARY_DIR}/layer-check.stamp
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DLAYERS=${PECM_LAYER_GRAPH}
          -P ${PROJECT_SOURCE_DIR}/cmake/LayerCheck.cmake
  COMMAND ${CMAKE_COMMAND} -E touch ${CMAKE_BINARY_DIR}/layer-check.stamp
  DEPENDS ${pecm_checked_sources} ${PECM_LAYER_GRAPH} ${PROJECT_SOURCE_DIR}/cmake/LayerCheck.cmake
  COMMENT "Checking the framework's layers (includes against the target graph)")
add_custom_target(pecm_layer_check ALL DEPENDS ${CMAKE_BINARY_DIR}/layer-check.stamp)
