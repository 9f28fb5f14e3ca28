cmake_minimum_required(VERSION 3.20)
project(pecm VERSION 0.1.0 LANGUAGES C CXX)

option(PECM_WITH_OPENMP "Build with OpenMP (the particle loops on all cores)" ON)
option(PECM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(PECM_BUILD_BENCH "Build benchmarks" OFF)
option(PECM_WERROR "Treat warnings as errors" OFF)
option(PECM_NATIVE "Compile with -march=native" OFF)
option(PECM_FUZZ "Build the libFuzzer targets (clang; make fuzz)" OFF)
option(PECM_WITH_PYTHON "Build the pecm Python module (pybind11; docs/python.md)" ON)
option(PECM_WITH_MPI "Build with MPI domain decomposition on Zoltan (docs/distributed.md)" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_BUILD_RPATH ${CMAKE_BINARY_DIR}/lib)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS filesystem program_options)
find_package(GTest REQUIRED)
find_package(tomlplusplus REQUIRED)
if(PECM_WITH_OPENMP)
  find_package(OpenMP REQUIRED)
endif()
# MPI runs (mpirun -n R pecm run ...): on when MPI and Zoltan are found, as Debian's SUNDIALS
# package brings them both; the serial build is the same code on one rank without them.
if(PECM_WITH_MPI)
  find_package(MPI COMPONENTS C CXX)
  find_package(Zoltan CONFIG)
  if(MPI_FOUND AND Zoltan_FOUND)
    message(STATUS "pecm: MPI ${MPI_CXX_VERSION} and Zoltan ${Zoltan_VERSION}: distributed runs on")
  else()
    message(STATUS "pecm: MPI or Zoltan not found, distributed runs off")
    set(PECM_WITH_MPI OFF)
  endif()
endif()
# HDF5's C library (pecm uses no C++ HDF5 API): with MPI its parallel build, through which every
# rank writes its rows of the one output file (Debian: libhdf5-openmpi-dev, which
# libsundials-dev brings); a build with MPI but a serial HDF5 runs on one rank only.
if(PECM_WITH_MPI)
  set(HDF5_PREFER_PARALLEL TRUE)
endif()
find_package(HDF5 REQUIRED COMPONENTS C)
if(PECM_WITH_MPI AND NOT HDF5_IS_PARALLEL)
  message(STATUS "pecm: HDF5 ${HDF5_VERSION} is not the parallel library, distributed runs off")
  set(PECM_WITH_MPI OFF)
endif()

add_library(pecm_warnings INTERFACE)
# -Wno-restrict: GCC 12 false positive on std::string concatenation (GCC bug 105329). The
# middle-end's -Warray-bounds, -Wstringop-overflow and -Wstringop-overread report libstdc++'s
# inlined string copies as well (GCC bugs 105651, 106199) once the standard headers come from
# a precompiled header, where GCC no longer treats them as system headers; the sanitizer
# build, which checks every access at run time, stands in for them (docs/decisions.md).
target_compile_options(pecm_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-array-bounds
                       -Wno-stringop-overflow -Wno-stringop-overread>)
# No errno from the math library (nothing here reads it): std::sqrt is then one instruction,
# without a call for negative arguments that the pair loops would have to assume may write
# any memory, which kept the sweeps' options and array pointers from staying in registers
# (docs/architecture.md). The results are the same bits.
target_compile_options(pecm_warnings INTERFACE -fno-math-errno)
if(PECM_WERROR)
  target_compile_options(pecm_warnings INTERFACE -Werror)
endif()
if(PECM_NATIVE)
  target_compile_options(pecm_warnings INTERFACE -march=native)
endif()
if(PECM_SANITIZE)
  # Any undefined behaviour stops the process (a test then fails), not only a report.
  target_compile_options(pecm_warnings INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(pecm_warnings INTERFACE -fsanitize=address,undefined)
endif()

if(PECM_FUZZ)
  # Coverage-guided: every pecm library is instrumented, and toml++ is compiled header-only into
  # them (not Debian's shared library) so that the TOML parser is instrumented too. Its
  # assertions are off (TOML_ASSERT), as in the library pecm links: toml++ 3.3 asserts on some
  # malformed input that its assertion-free build reports as a syntax error (a known bug, fixed
  # upstream after 3.3: marzer/tomlplusplus#301; tests/data/fuzz_regressions/assert_*.toml).
  # NDEBUG is not the switch: with clang it turns those assertions into __builtin_assume.
  target_compile_options(pecm_warnings INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(pecm_warnings INTERFACE -fsanitize=address,undefined)
  set_property(TARGET tomlplusplus::tomlplusplus PROPERTY INTERFACE_COMPILE_OPTIONS
               -DTOML_HEADER_ONLY=1 "-DTOML_ASSERT(expr)=static_assert(true)")
endif()

add_compile_definitions(PECM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                        PECM_PLUGIN_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}")

add_subdirectory(framework)
add_subdirectory(materials)
add_subdirectory(physics)
add_subdirectory(plugins)
add_subdirectory(apps)
if(PECM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(PECM_FUZZ)
  add_subdirectory(fuzz)
endif()

enable_testing()
add_subdirectory(tests)
if(PECM_WITH_PYTHON)
  add_subdirectory(python)
endif()

# The installed CMake package for plugins built outside the tree (find_package(pecm)).
include(cmake/PecmInstall.cmake)
