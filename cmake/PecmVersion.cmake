# The program's version, written at every build (a custom target runs this script):
#   cmake -DSOURCE=<tree> -DVERSION=<project version> -DFLAGS=<build flags> -DOUT=<file>
#     -P cmake/PecmVersion.cmake
# OUT defines PECM_PROGRAM_VERSION as VERSION+g<git describe --always --dirty> (VERSION alone
# outside a git checkout) and PECM_BUILD_FLAGS as FLAGS; the file is rewritten only when its
# text changes, so a build without a new commit recompiles nothing.
cmake_minimum_required(VERSION 3.20)

set(version "${VERSION}")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${SOURCE}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" describe --always --dirty --abbrev=10
                  WORKING_DIRECTORY "${SOURCE}" OUTPUT_VARIABLE described
                  OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE status ERROR_QUIET)
  if(status EQUAL 0 AND described)
    set(version "${VERSION}+g${described}")
  endif()
endif()
string(REPLACE "\\" "\\\\" flags "${FLAGS}")
string(REPLACE "\"" "\\\"" flags "${flags}")
set(text "// Written by cmake/PecmVersion.cmake at build time.\n#define PECM_PROGRAM_VERSION \"${version}\"\n#define PECM_BUILD_FLAGS \"${flags}\"\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
else()
  set(old "")
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
