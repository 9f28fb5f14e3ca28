#pragma once
// A name -> factory map for one extension point (matter class, EOS, method, module, boundary).
// Registries are owned by a run's Catalog, never global. Unknown names produce the sorted list
// of valid ones; registering a name twice is an error.
#include <algorithm>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/base/Errors.hpp"

namespace pecm {

std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

template <class Factory>
class Registry {
 public:
  struct Entry {
    std::string name;
    std::string description;
    std::string origin;  // "built-in" or the plugin file
    Factory create;
  };

  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  void add(std::string name, std::string description, Factory create, std::string origin) {
    if (entries_.count(name)) {
      throw std::logic_error("duplicate " + kind_ + " '" + name + "' (from " + origin +
                             "; already registered by " + entries_.at(name).origin + ")");
    }
    Entry e{name, std::move(description), std::move(origin), std::move(create)};
    entries_.emplace(std::move(name), std::move(e));
  }

  bool contains(const std::string& name) const { return entries_.count(name) > 0; }

  // The entry called `name`; `where` prefixes the error (e.g. "scene.toml:3:1: matter.0.class").
  const Entry& at(const std::string& name, const std::string& where) const {
    auto it = entries_.find(name);
    if (it != entries_.end()) return it->second;
    const auto valid = names();
    const std::string near = closestMatch(name, valid);
    std::string list;
    for (const auto& n : valid) list += (list.empty() ? "" : ", ") + n;
    throw InputError(where + ": unknown " + kind_ + " '" + name + "'" +
                     (near.empty() ? "" : "; did you mean '" + near + "'?") + " Valid " + kind_ +
                     " names: " + list);
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& [n, e] : entries_) out.push_back(n);
    return out;
  }
  std::vector<const Entry*> entries() const {
    std::vector<const Entry*> out;
    for (const auto& [n, e] : entries_) out.push_back(&e);
    return out;
  }
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  std::map<std::string, Entry> entries_;
};

}  // namespace pecm
