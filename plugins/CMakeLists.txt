# Example plugins, built as shared libraries into build/lib/.
add_library(pecm_stiffened_gas MODULE stiffened_gas/StiffenedGasPlugin.cpp)
target_link_libraries(pecm_stiffened_gas PRIVATE pecm_framework pecm_warnings)
set_target_properties(pecm_stiffened_gas PROPERTIES PREFIX "lib")

add_library(pecm_body_force MODULE body_force/BodyForcePlugin.cpp)
target_link_libraries(pecm_body_force PRIVATE pecm_framework pecm_warnings)
set_target_properties(pecm_body_force PROPERTIES PREFIX "lib")
