# libFuzzer targets (clang only): make fuzz.
add_executable(pecm_scene_fuzzer scene_fuzzer.cpp)
target_link_libraries(pecm_scene_fuzzer PRIVATE pecm_physics pecm_warnings)
target_link_options(pecm_scene_fuzzer PRIVATE -fsanitize=fuzzer)
# The fuzzer parses and validates: the method modules are built (their options checked) but never
# stepped, so their kernels are compiled without optimisation, a third of the compile time of
# -O1 with the sanitizers (16 s against 49 s for CspmHydro.cpp). The parser and validator
# (framework, materials) keep the build type's -O1.
target_compile_options(pecm_physics PRIVATE -O0)
