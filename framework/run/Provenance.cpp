#include "framework/run/Provenance.hpp"

#include <fstream>
#include <sstream>

#include "framework/base/Sha256.hpp"
#include "framework/run/Version.hpp"

namespace pecm {

std::string fileSha256(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "unreadable";
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return sha256Hex(bytes.str());
}

Provenance provenanceOf(const Scene& scene, const Catalog& catalog) {
  Provenance p;
  p.version = programVersion();
  p.buildFlags = buildFlags();
  p.sceneFile = scene.document->originFile();
  p.sceneSha256 = sha256Hex(scene.document->originText());
  p.overrides = scene.document->overrides();
  p.method = scene.method;
  for (const auto& plugin : catalog.plugins()) {
    p.plugins.push_back({plugin.file.string(), fileSha256(plugin.file.string())});
  }
  p.effectiveScene = scene.document->effectiveText();
  return p;
}

std::string Provenance::overridesText() const {
  std::string text;
  for (const auto& o : overrides) text += (text.empty() ? "" : "; ") + o;
  return text;
}

std::string Provenance::pluginsText() const {
  std::string text;
  for (const auto& plugin : plugins) {
    text += (text.empty() ? "" : "\n") + plugin.file + " sha256:" + plugin.sha256;
  }
  return text;
}

std::string Provenance::summary() const {
  std::string text = "pecm " + version + "\nbuild: " + buildFlags + "\nscene: " + sceneFile +
                     " (sha256:" + sceneSha256 +
                     ")\noverrides: " + (overrides.empty() ? "none" : overridesText()) +
                     "\nmethod: " + method + "\n";
  for (const auto& plugin : plugins) {
    text += "plugin: " + plugin.file + " (sha256:" + plugin.sha256 + ")\n";
  }
  return text;
}

}  // namespace pecm
