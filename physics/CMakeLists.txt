add_library(pecm_physics SHARED
  PhysicsBuiltins.cpp
  PhysicsKeys.cpp
  beam/BeamDeposition.cpp
  burn/ProgramBurn.cpp
  conduction/HeatConduction.cpp
  boundaries/BufferBoundary.cpp
  boundaries/MirrorBoundaries.cpp
  common/DensitySummation.cpp
  common/ReproducingKernel.cpp
  common/VelocityDivergence.cpp
  crksph/CrkHydro.cpp
  cspm/CspmHydro.cpp
  gradh/GradhDensity.cpp
  gradh/GradhHydro.cpp
  gsph/GsphHydro.cpp
  msph/MsphCorrection.cpp
  msph/MsphHydro.cpp
  pecm/PecmHydro.cpp
  pecm/PecmReading.cpp
  rkpm/RkpmHydro.cpp
  sph/SphHydro.cpp
)
target_link_libraries(pecm_physics PUBLIC pecm_materials PRIVATE pecm_warnings)
target_precompile_headers(pecm_physics PRIVATE <Eigen/Dense>
                          ${PROJECT_SOURCE_DIR}/framework/catalog/Catalog.hpp
                          ${PROJECT_SOURCE_DIR}/framework/scene/Scene.hpp)
