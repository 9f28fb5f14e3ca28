#pragma once
// The program's version and build flags (cmake/PecmVersion.cmake writes them at every build):
// `pecm --version` prints them, and every output file records the version (the HDF5 root's
// pecm_version attribute).
namespace pecm {

// The project version and the commit: "0.1.0+g<git describe --always --dirty>".
const char* programVersion();
// The build type, the compiler and its flags.
const char* buildFlags();

}  // namespace pecm
