# libFuzzer targets (clang only): make fuzz.
add_executable(pecm_scene_fuzzer scene_fuzzer.cpp)
target_link_libraries(pecm_scene_fuzzer PRIVATE pecm_physics pecm_warnings)
target_link_options(pecm_scene_fuzzer PRIVATE -fsanitize=fuzzer)
