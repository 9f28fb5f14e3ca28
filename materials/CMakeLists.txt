add_library(pecm_materials SHARED
  ElasticPlasticStrength.cpp
  Explosive.cpp
  Fluid.cpp
  IdealGasEos.cpp
  JohnsonCookStrength.cpp
  JwlEos.cpp
  LinearMieGruneisenEos.cpp
  MaterialsBuiltins.cpp
  MaterialsKeys.cpp
  MieGruneisenEos.cpp
  RayBeam.cpp
  Solid.cpp
  SteinbergGuinanStrength.cpp
  TillotsonEos.cpp
)
target_link_libraries(pecm_materials PUBLIC pecm_framework PRIVATE pecm_warnings)
target_precompile_headers(pecm_materials PRIVATE <Eigen/Dense>
                          ${PROJECT_SOURCE_DIR}/framework/catalog/Catalog.hpp)
