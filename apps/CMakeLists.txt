add_executable(pecm main.cpp Commands.cpp CompareCommand.cpp BenchCommand.cpp ChildRun.cpp
               StressCommand.cpp CheckEosCommand.cpp)
target_compile_definitions(pecm PRIVATE PECM_APPS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(pecm PRIVATE pecm_physics Boost::program_options pecm_warnings)
target_precompile_headers(pecm PRIVATE ${PROJECT_SOURCE_DIR}/framework/run/Simulation.hpp)
