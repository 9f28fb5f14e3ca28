#pragma once
// A scene table of one value per substantial matter, by matter name (a beam's absorption, a
// module's conductivity): { metal = 50.0, gas = 0.02 }. Values are >= 0; a matter the table
// leaves out gets 0; a name that is no substantial matter of the scene is bad input, named
// with the valid ones.
#include <string>
#include <vector>

#include "framework/core/SubstantialMatter.hpp"
#include "framework/scene/SceneNode.hpp"

namespace pecm {

// The values indexed by matter id; `key` must hold a table (or be absent: all 0).
inline std::vector<double> perMatter(const SceneNode& node, const char* key,
                                     const std::vector<const SubstantialMatter*>& matters) {
  std::vector<double> out(matters.size(), 0.0);
  if (!node.has(key)) return out;
  if (!node.isTable(key)) {
    node.fail(key, "must be a table of matter names, e.g. { metal = 1.0 }");
  }
  const SceneNode table = node.table(key);
  std::string names;
  for (const SubstantialMatter* m : matters) names += (names.empty() ? "" : ", ") + m->name();
  for (const std::string& name : table.keys()) {
    bool found = false;
    for (const SubstantialMatter* m : matters) {
      if (m->name() == name) {
        out[static_cast<std::size_t>(m->id())] = table.positive(name, 0.0, /*allowZero=*/true);
        found = true;
      }
    }
    if (!found) {
      table.fail(name, "is no substantial matter of the scene; valid names: " + names);
    }
  }
  return out;
}

}  // namespace pecm
