# Microbenchmarks (PECM_BUILD_BENCH=ON; `make bench-micro`), Google Benchmark from Debian's
# libbenchmark-dev.
find_package(benchmark REQUIRED)
add_executable(pecm_micro MicroBenchmarks.cpp)
target_link_libraries(pecm_micro PRIVATE pecm_physics benchmark::benchmark pecm_warnings)
