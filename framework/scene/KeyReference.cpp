#include "framework/scene/KeyReference.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>

namespace pecm {

void KeyReference::add(KeyInfo info) {
  keys_.push_back(std::move(info));
}

std::vector<const KeyInfo*> KeyReference::find(std::string_view table, std::string_view key) const {
  std::vector<const KeyInfo*> found;
  for (const KeyInfo& k : keys_) {
    // MATTER stands for any matter's name (tables keyed by the scene's matters).
    if (k.table == table && (k.key == key || k.key == "MATTER")) found.push_back(&k);
  }
  return found;
}

std::vector<const KeyInfo*> KeyReference::tables(std::string_view prefix) const {
  std::vector<const KeyInfo*> found;
  for (const KeyInfo& k : keys_) {
    if (k.table.compare(0, prefix.size(), prefix) == 0) found.push_back(&k);
  }
  // Grouped by table, each table's keys in the order they were added.
  std::stable_sort(found.begin(), found.end(),
                   [](const KeyInfo* a, const KeyInfo* b) { return a->table < b->table; });
  return found;
}

std::string referenceTable(std::string_view path) {
  std::string out, part;
  auto flush = [&] {
    const bool index = !part.empty() && std::all_of(part.begin(), part.end(), [](unsigned char c) {
      return std::isdigit(c);
    });
    out += (out.empty() ? "" : ".") + (index ? std::string("N") : part);
    part.clear();
  };
  for (char c : path) {
    if (c == '.') {
      flush();
    } else {
      part += c;
    }
  }
  if (!part.empty()) flush();
  return out;
}

std::string KeyReference::text(std::string_view prefix) const {
  std::ostringstream s;
  std::string table = "\x01";
  for (const KeyInfo* k : tables(prefix)) {
    if (k->table != table) {
      table = k->table;
      s << (s.tellp() > 0 ? "\n" : "") << "[" << (table.empty() ? "top level" : table) << "]\n";
    }
    s << "  " << k->key << " (" << k->type << (k->unit.empty() ? "" : ", " + k->unit)
      << "; default " << k->fallback << (k->allowed.empty() ? "" : "; " + k->allowed)
      << (k->applies.empty() ? "" : "; with " + k->applies) << ")\n      " << k->meaning << "\n";
  }
  return s.str();
}

std::string KeyReference::markdown() const {
  std::ostringstream s;
  s << "# Scene key reference\n\n"
       "Every key a scene may hold, generated from the program's key registry "
       "(framework/scene/KeyReference.hpp) by `pecm keys --markdown` (`make scene-reference`); "
       "a test fails when a key is read but missing here, and when this page differs from the "
       "registry. `pecm keys TABLE` prints one table's keys. Units are SI. A table of an array "
       "is written with N for the index: `matter.N.eos` is the `eos` table of the N-th "
       "`[[matter]]` (0 first), which `--set` writes `matter.0.eos.gamma=1.4` (or by name: "
       "`matter.metal.eos.gamma=1.4`), and which errors name the same way.\n";
  std::string table = "\x01";
  for (const KeyInfo* k : tables({})) {
    if (k->table != table) {
      table = k->table;
      s << "\n## " << (table.empty() ? "Top level" : "`" + table + "`") << "\n\n"
        << "| key | type | unit | default | allowed | with | meaning |\n"
        << "|---|---|---|---|---|---|---|\n";
    }
    auto cell = [](std::string v) {
      std::string out;
      for (char c : v) out += c == '|' ? std::string("\\|") : std::string(1, c);
      return out.empty() ? std::string("") : out;
    };
    s << "| `" << k->key << "` | " << cell(k->type) << " | " << cell(k->unit) << " | "
      << cell(k->fallback) << " | " << cell(k->allowed) << " | " << cell(k->applies) << " | "
      << cell(k->meaning) << " |\n";
  }
  return s.str();
}

}  // namespace pecm
