# The pecm Python module (docs/python.md): the package build/python/pecm/ holds __init__.py
# (the pure-Python part: read) and the compiled extension _pecm, which links the libraries the
# pecm program links, so that a run from Python is the run of `pecm run` bit for bit.
if(PECM_SANITIZE OR PECM_FUZZ)
  # A sanitized extension needs the sanitizer runtime preloaded into the interpreter.
  message(STATUS "pecm Python module: not built with PECM_SANITIZE or PECM_FUZZ")
  return()
endif()

# Debian's interpreter, the one python3-numpy, python3-h5py and python3-pybind11 belong to
# (another python3 on PATH may lack them); -DPython3_EXECUTABLE=... picks another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(pecm_python_dir ${CMAKE_BINARY_DIR}/python/pecm)
pybind11_add_module(_pecm MODULE NO_EXTRAS PecmModule.cpp PecmSimulation.cpp)
target_link_libraries(_pecm PRIVATE pecm_physics pecm_warnings)
set_target_properties(_pecm PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${pecm_python_dir})
configure_file(pecm/__init__.py ${pecm_python_dir}/__init__.py COPYONLY)

add_test(NAME python.pecm_module
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/python/test_pecm_module.py)
set_tests_properties(python.pecm_module PROPERTIES LABELS python
  ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PECM_BIN=$<TARGET_FILE:pecm>;PECM_SOURCE_DIR=${PROJECT_SOURCE_DIR};OMP_NUM_THREADS=1")
