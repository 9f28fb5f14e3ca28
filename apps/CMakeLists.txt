add_executable(pecm main.cpp Commands.cpp)
target_link_libraries(pecm PRIVATE pecm_physics Boost::program_options pecm_warnings)
