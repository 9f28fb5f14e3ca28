#pragma once
// The reference of every scene key (docs/scene-reference.md, `pecm keys [TABLE]`): its table,
// type, unit, default, allowed values and one line of meaning. The framework, the built-in
// materials and physics, and each plugin add the keys they read (through the catalog); a test
// builds every scene of the tree and fails on a key that was read but is not here
// (tests/test_key_reference.cpp). Tables of arrays are written with N for the index
// ("matter.N.eos"), the notation errors and --set use with the index itself.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pecm {

struct KeyInfo {
  std::string table;     // "run", "matter.N", "matter.N.eos", "module.N", "pecm"
  std::string key;       // "t_end"
  std::string type;      // "number", "integer", "string", "boolean", "array", "table", ...
  std::string unit;      // SI unit, or "" for none
  std::string fallback;  // the default ("required" if there is none)
  std::string allowed;   // "> 0", "\"a\" | \"b\"", ...
  std::string meaning;   // one line
  std::string applies;   // "" or the condition it belongs to: "eos type \"jwl\"", "method pecm"
};

class KeyReference {
 public:
  void add(KeyInfo info);
  void add(std::initializer_list<KeyInfo> infos) {
    for (const KeyInfo& i : infos) add(i);
  }
  const std::vector<KeyInfo>& all() const { return keys_; }
  // The entries of `table` and `key` (a key may mean different things under different
  // conditions: rho0 of two EOS types). An entry whose key is MATTER stands for the name of any
  // matter of the scene (module.N.conductivity's keys).
  std::vector<const KeyInfo*> find(std::string_view table, std::string_view key) const;
  // The entries whose table starts with `prefix` (all for an empty one), in table order.
  std::vector<const KeyInfo*> tables(std::string_view prefix) const;
  // Aligned text, one key per line, grouped by table (pecm keys).
  std::string text(std::string_view prefix = {}) const;
  // The Markdown reference (docs/scene-reference.md).
  std::string markdown() const;

 private:
  std::vector<KeyInfo> keys_;
};

// A scene path with every array index written as N: "matter.1.eos" -> "matter.N.eos".
std::string referenceTable(std::string_view path);

// The keys of the framework's own tables ([run], [discretization], [integrator], [output],
// [boundary], [guards], [metrics], the plugins list and the keys every matter has).
void addSceneKeys(KeyReference& keys);

}  // namespace pecm
