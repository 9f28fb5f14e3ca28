add_library(pecm_framework SHARED
  core/Catalog.cpp
  core/FrameworkBuiltins.cpp
  core/ModularizingFactors.cpp
  core/Shape.cpp
  core/SubstantialMatter.cpp
  diagnostics/ErrorMetrics.cpp
  diagnostics/InterfaceGap.cpp
  diagnostics/RadialMetrics.cpp
  exact/ExactRiemannSolver.cpp
  exact/Hugoniot.cpp
  exact/Isentrope.cpp
  exact/RadialProblem.cpp
  exact/RiemannProblem.cpp
  exact/SedovSolution.cpp
  exact/ChapmanJouguet.cpp
  io/Hdf5Reader.cpp
  io/Hdf5Writer.cpp
  io/XdmfWriter.cpp
  kernels/Kernels.cpp
  neighbors/NeighborList.cpp
  run/EosModule.cpp
  run/Fields.cpp
  run/Lattice.cpp
  run/Scheduler.cpp
  run/Simulation.cpp
  run/SimulationModules.cpp
  run/SimulationParticles.cpp
  run/SimulationRun.cpp
  run/RunGuards.cpp
  run/Restart.cpp
  scene/Scene.cpp
  scene/SceneDocument.cpp
  scene/SceneNode.cpp
  scene/TomlSafety.cpp
  time/ArkodeIntegrator.cpp
  time/ButcherTables.cpp
  time/ParallelVectorOps.cpp
)
target_include_directories(pecm_framework PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(pecm_framework PUBLIC BOOST_DLL_USE_STD_FS)
target_link_libraries(pecm_framework
  PUBLIC Eigen3::Eigen SUNDIALS::arkode_shared SUNDIALS::nvecserial_shared
         tomlplusplus::tomlplusplus Boost::filesystem ${CMAKE_DL_LIBS}
  PRIVATE HDF5::HDF5 pecm_warnings)
if(PECM_WITH_OPENMP)
  target_link_libraries(pecm_framework PUBLIC OpenMP::OpenMP_CXX)
endif()
