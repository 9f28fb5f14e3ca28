#pragma once
// How a result was made, recorded by every output (the HDF5 root's attributes, the compare and
// bench tables and figures; docs/output-format.md, "Provenance"): the program version and build
// flags, the scene file and its checksum, the command line's overrides, the method, each plugin
// library with its checksum, and the effective scene (the file with the overrides applied) as
// TOML text. `pecm run --restart FILE.h5` rebuilds the run from the recorded effective scene.
#include <string>
#include <vector>

#include "framework/catalog/Catalog.hpp"
#include "framework/scene/Scene.hpp"

namespace pecm {

struct PluginRecord {
  std::string file;    // the library loaded (its resolved path)
  std::string sha256;  // of its bytes; "unreadable" if the file cannot be read again
};

struct Provenance {
  std::string version;                 // programVersion()
  std::string buildFlags;              // buildFlags()
  std::string sceneFile;               // as given on the command line
  std::string sceneSha256;             // of the file's text before overrides
  std::vector<std::string> overrides;  // KEY=VALUE, in order (--method is run.method="NAME")
  std::string method;
  std::vector<PluginRecord> plugins;
  std::string effectiveScene;  // TOML text, overrides applied

  // One "key: value" line per item (plugins one line each), the effective scene left out.
  std::string summary() const;
  // The overrides joined by "; " (empty: none).
  std::string overridesText() const;
  // The plugins as "FILE sha256:HEX" lines.
  std::string pluginsText() const;
};

Provenance provenanceOf(const Scene& scene, const Catalog& catalog);

// SHA-256 of a file's bytes as hex, or "unreadable".
std::string fileSha256(const std::string& file);

}  // namespace pecm
