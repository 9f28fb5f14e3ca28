include(GoogleTest)

# pecm_test(NAME SOURCES... [LABELS L...] [LONG FILTER]): a GoogleTest program, each test a
# CTest test with the program's labels. The tests that the GoogleTest filter FILTER selects
# ("Suite.Name:*Other.Name*") get the label "long" as well: whole runs that take minutes under
# the sanitizers, which CI's sanitizer job leaves out (-LE) and `make test` runs.
function(pecm_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "LONG" "LABELS")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE pecm_physics GTest::gtest_main HDF5::HDF5 pecm_warnings)
  target_compile_definitions(${name} PRIVATE PECM_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}")
  # The test programs' own code is checks around runs of the libraries (built -O3): -O1 is
  # enough for it and takes a third less to compile (docs/architecture.md).
  target_compile_options(${name} PRIVATE -O1)
  # One precompiled header for every test program (they share their flags): GoogleTest and
  # the run's headers (Eigen, toml++, Boost.DLL behind them) are parsed once, not 40 times.
  get_property(pch_origin GLOBAL PROPERTY PECM_TEST_PCH_ORIGIN)
  if(pch_origin)
    target_precompile_headers(${name} REUSE_FROM ${pch_origin})
  else()
    target_precompile_headers(${name} PRIVATE <gtest/gtest.h>
                              ${PROJECT_SOURCE_DIR}/framework/run/Simulation.hpp
                              ${PROJECT_SOURCE_DIR}/physics/PhysicsBuiltins.hpp)
    set_property(GLOBAL PROPERTY PECM_TEST_PCH_ORIGIN ${name})
  endif()
  # One OpenMP thread per test: ctest runs tests side by side (-j), and spinning OpenMP teams
  # on shared cores slow each other threefold. tests/test_threads.cpp sets its own counts.
  set(properties ENVIRONMENT OMP_NUM_THREADS=1)
  if(arg_LABELS)
    list(APPEND properties LABELS "${arg_LABELS}")
  endif()
  if(arg_LONG)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${arg_LONG}"
                         PROPERTIES ${properties})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${arg_LONG}"
                         PROPERTIES ENVIRONMENT OMP_NUM_THREADS=1 LABELS "long;${arg_LABELS}")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
  endif()
endfunction()

pecm_test(test_kernels test_kernels.cpp)
# Distributed runs (docs/distributed.md), label mpi: the program on 1-3 ranks, and the halo
# checked on 2 and 3 ranks by a test program that mpirun starts.
if(PECM_WITH_MPI)
  pecm_test(test_distributed test_distributed.cpp LABELS mpi)
  add_dependencies(test_distributed pecm)
  add_executable(test_halo test_halo.cpp)
  target_link_libraries(test_halo PRIVATE pecm_physics GTest::gtest pecm_warnings)
  foreach(ranks 1 2 3)
    add_test(NAME Halo.OnRanks${ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} -n ${ranks} --oversubscribe --bind-to none
                     $<TARGET_FILE:test_halo>)
    set_tests_properties(Halo.OnRanks${ranks} PROPERTIES LABELS mpi
      ENVIRONMENT "OMP_NUM_THREADS=1;OMP_WAIT_POLICY=passive;OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  endforeach()
endif()
pecm_test(test_neighbors test_neighbors.cpp)
pecm_test(test_eos test_eos.cpp)
# pecm check-eos and the EOS consistency checks (framework/core/EosConsistency.hpp).
pecm_test(test_check_eos test_check_eos.cpp)
add_dependencies(test_check_eos pecm pecm_stiffened_gas)
# The metal EOS of solids (materials/MieGruneisenEos.hpp).
pecm_test(test_metal_eos test_metal_eos.cpp)
add_dependencies(test_metal_eos pecm)
# Strength models, the radial return and the objective stress rate (docs/solids.md).
pecm_test(test_strength test_strength.cpp)
add_dependencies(test_strength pecm)
pecm_test(test_scenes test_scenes.cpp)
pecm_test(test_cli test_cli.cpp)
pecm_test(test_provenance test_provenance.cpp)
add_dependencies(test_provenance pecm pecm_body_force)
pecm_test(test_plausibility test_plausibility.cpp)
pecm_test(test_key_reference test_key_reference.cpp LONG "KeyReference.EveryKeyABuildReadsIsDocumented")
add_dependencies(test_key_reference pecm)
add_dependencies(test_plausibility pecm)
pecm_test(test_toml_safety test_toml_safety.cpp)
pecm_test(test_integrator test_integrator.cpp)
pecm_test(test_leapfrog test_leapfrog.cpp)
pecm_test(test_bins test_bins.cpp)
pecm_test(test_sph test_sph.cpp)
pecm_test(test_hdf5_output test_hdf5_output.cpp)
pecm_test(test_plugins test_plugins.cpp)
add_dependencies(test_plugins pecm_stiffened_gas pecm_body_force pecm)
add_dependencies(test_scenes pecm)
pecm_test(test_exact_riemann test_exact_riemann.cpp)
pecm_test(test_sedov_solution test_sedov_solution.cpp)
pecm_test(test_error_metrics test_error_metrics.cpp)
add_dependencies(test_error_metrics pecm)
pecm_test(test_corrections test_corrections.cpp)
pecm_test(test_methods test_methods.cpp)
pecm_test(test_pecm_readings test_pecm_readings.cpp)
pecm_test(test_interfaces test_interfaces.cpp)
pecm_test(test_paper_regression test_paper_regression.cpp LONG "*PaperRegression.MatchesTheRecordedErrors*")
pecm_test(test_contact_riemann test_contact_riemann.cpp)
pecm_test(test_pair_physics test_pair_physics.cpp)
pecm_test(test_gradh test_gradh.cpp)
pecm_test(test_gsph test_gsph.cpp)
pecm_test(test_scheduler test_scheduler.cpp)
pecm_test(test_fields test_fields.cpp)
# The sweep of every method over every paper scene at 1 mm (49 runs): 137 test-seconds of the
# suite, 3747 under the sanitizers (31 min on two cores, timed under load), so CI's sanitizer
# run leaves it out (-LE sweep; docs/decisions.md).
pecm_test(test_paper_scenes test_paper_scenes.cpp LABELS sweep)
pecm_test(test_bench test_bench.cpp)
pecm_test(test_multid test_multid.cpp
          LONG "*PlanarSod.EveryMethodRunsTheStripAndTheSlab*:PlanarSod.CspmHolds*")
pecm_test(test_shapes test_shapes.cpp)
pecm_test(test_threads test_threads.cpp)
pecm_test(test_vector_ops test_vector_ops.cpp)
pecm_test(test_radial test_radial.cpp LONG "RadialRuns.SedovTwoDimensionalAtTheScenesResolution")
pecm_test(test_beam test_beam.cpp)
pecm_test(test_conduction test_conduction.cpp LONG "HeatConduction.ImplicitSteps*")
pecm_test(test_jwl test_jwl.cpp)
pecm_test(test_burn test_burn.cpp)
add_dependencies(test_burn pecm pecm_body_force)
add_dependencies(test_conduction pecm)
# The coarse Noh run is 25 s in Release: under the sanitizers it goes with the sweep.
pecm_test(test_noh_run test_noh_run.cpp LABELS sweep)
pecm_test(test_scene_readings test_scene_readings.cpp LABELS sweep)
pecm_test(test_reliability test_reliability.cpp
          LONG "Determinism.SameSceneTwiceIsBitwiseIdentical:Stress.ClassifiesStableStoppedAndFailedRuns")
add_dependencies(test_reliability pecm)
# A plugin built for another plugin ABI (tests/data/bad_scenes/plugin_wrong_abi.toml).
add_library(pecm_test_old_abi MODULE plugins/OldAbiPlugin.cpp)
target_link_libraries(pecm_test_old_abi PRIVATE pecm_framework pecm_warnings)
set_target_properties(pecm_test_old_abi PROPERTIES PREFIX "lib")
add_dependencies(test_scenes pecm_test_old_abi)
# Where ParaView is installed (Debian's paraview and python3-paraview; not in CI, which does not
# install them): the runs' XDMF files open in it with every field (docs/output-format.md).
find_program(PECM_PVPYTHON pvpython)
if(PECM_PVPYTHON)
  add_test(NAME ParaView.OpensTheRunsXdmfWithEveryField
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview_check.sh $<TARGET_FILE:pecm>
                   ${PECM_PVPYTHON} ${CMAKE_SOURCE_DIR})
  set_tests_properties(ParaView.OpensTheRunsXdmfWithEveryField PROPERTIES LABELS paraview)
endif()
# The two example plugins built outside the source tree (plugins/out-of-tree) against pecm
# installed into a temporary prefix (find_package(pecm)) and loaded by a scene that the
# installed program runs (docs/plugins.md): a CMake install, configure and build of its own,
# with the sweep.
add_test(NAME Plugins.BuildOutOfTheTreeAndLoad
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/plugins_out_of_tree.sh ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR} ${CMAKE_COMMAND})
set_tests_properties(Plugins.BuildOutOfTheTreeAndLoad PROPERTIES LABELS sweep)

# The framework's layers (docs/architecture.md): the documented graph is the one the targets
# hold; the include check refuses an upward include (a fixture tree with one) and a graph whose
# layer depends on one above it.
set(layer_check ${PROJECT_SOURCE_DIR}/cmake/LayerCheck.cmake)
add_test(NAME Layers.DocumentedGraphIsTheBuilt
         COMMAND ${CMAKE_COMMAND} -DMODE=doc -DDOC=${PROJECT_SOURCE_DIR}/docs/architecture.md
                 -DLAYERS=${PECM_LAYER_GRAPH} -P ${layer_check})
add_test(NAME Layers.TheTreeFollowsTheGraph
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DLAYERS=${PECM_LAYER_GRAPH}
                 -P ${layer_check})
add_test(NAME Layers.UpwardIncludeIsRefused
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/data/layers_upward
                 -DLAYERS=${PECM_LAYER_GRAPH} -P ${layer_check})
set_tests_properties(Layers.UpwardIncludeIsRefused PROPERTIES PASS_REGULAR_EXPRESSION
  "framework/core/Upward.hpp: includes \"framework/run/Simulation.hpp\": layer core reaches only: core base scene kernels")
add_test(NAME Layers.CycleIsRefused
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/data/layers_upward
                 -DLAYERS=${CMAKE_CURRENT_SOURCE_DIR}/data/layers_upward/cycle-layers.txt
                 -P ${layer_check})
# CMake wraps a message's paragraph at a width that depends on the path's length: the pattern
# takes any white space between the words.
set_tests_properties(Layers.CycleIsRefused PROPERTIES PASS_REGULAR_EXPRESSION
  "layer[ \n]+core[ \n]+depends[ \n]+on[ \n]+'run',[ \n]+not[ \n]+listed[ \n]+below[ \n]+it")
