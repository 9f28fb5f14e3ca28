#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "framework/base/Errors.hpp"
#include "framework/scene/SceneNode.hpp"
#include "framework/scene/TomlSafety.hpp"

namespace pecm {

namespace {

// "matter.0.eos.gamma" into its parts; "matter[0].eos" is taken as "matter.0.eos" too.
std::vector<std::string> splitPath(std::string path) {
  std::string dotted;
  for (char c : path) {
    if (c == '[')
      dotted += '.';
    else if (c != ']')
      dotted += c;
  }
  std::vector<std::string> parts;
  std::stringstream s(dotted);
  std::string part;
  while (std::getline(s, part, '.')) parts.push_back(part);
  return parts;
}

bool isIndex(const std::string& s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c); });
}

// Parses an override value as TOML ("1e-4", "[0.0, 1.0]", "\"sph\""); a bare word, or text
// toml++ cannot take safely (TomlSafety.hpp), is a string.
toml::table parseValue(const std::string& value) {
  if (!findUnsafeTomlText(value)) {
    try {
      return toml::parse("value = " + value);
    } catch (const toml::parse_error&) {
    }
  }
  toml::table t;
  t.insert("value", value);
  return t;
}

}  // namespace

std::shared_ptr<SceneDocument> SceneDocument::load(const std::filesystem::path& file,
                                                   const std::vector<std::string>& overrides) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot open the scene file");
  std::ostringstream text;
  text << in.rdbuf();
  return fromString(text.str(), file, overrides);
}

std::shared_ptr<SceneDocument> SceneDocument::fromString(
    const std::string& text, const std::filesystem::path& name,
    const std::vector<std::string>& overrides) {
  auto doc = std::shared_ptr<SceneDocument>(new SceneDocument());
  doc->file_ = name;
  doc->stem_ = name.stem().string();
  doc->originFile_ = name.string();
  doc->originText_ = text;
  doc->text_ = text;
  if (const auto problem = findUnsafeTomlText(text)) {
    throw InputError(name.string() + ":" + std::to_string(problem->line) + ":" +
                     std::to_string(problem->column) + ": TOML syntax error: " + problem->message);
  }
  try {
    doc->table_ = toml::parse(text, name.string());
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError(name.string() + ":" + std::to_string(b.line) + ":" + std::to_string(b.column) +
                     ": TOML syntax error: " + std::string(e.description()));
  }
  for (const auto& o : overrides) doc->applyOverride(o);
  return doc;
}

void SceneDocument::applyOverride(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set " + assignment + ": expected KEY=VALUE, e.g. --set run.t_end=1e-5");
  }
  const std::string key = assignment.substr(0, eq);
  const auto parts = splitPath(key);
  toml::node* node = &table_;
  for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
    const std::string& part = parts[k];
    if (auto* t = node->as_table()) {
      toml::node* child = t->get(part);
      if (!child) child = &t->insert(part, toml::table{}).first->second;
      node = child;
    } else if (auto* a = node->as_array()) {
      toml::node* pick = nullptr;
      if (isIndex(part) && std::stoul(part) < a->size()) {
        pick = a->get(std::stoul(part));
      } else {
        for (auto& el : *a) {
          // An element by its name ([[matter]]) or its type ([[module]]).
          auto* et = el.as_table();
          for (const char* label : {"name", "type"}) {
            if (et && et->get(label) && et->get(label)->value<std::string>() == part) pick = &el;
          }
        }
      }
      if (!pick) {
        throw InputError("--set " + key + ": '" + part +
                         "' is neither an index nor the name or type of an element of the array");
      }
      node = pick;
    } else {
      throw InputError("--set " + key + ": '" + part + "' is not a table");
    }
  }
  auto* target = node->as_table();
  if (!target) throw InputError("--set " + key + ": the parent of the last key is not a table");
  toml::table parsed = parseValue(assignment.substr(eq + 1));
  target->insert_or_assign(parts.back(), std::move(*parsed.get("value")));
  // The parsed value carries positions in the one-line text "value = ...", not in the file:
  // its nodes are located by the --set instead (locate).
  markOverride(*target->get(parts.back()), assignment);
  overrideList_.push_back(assignment);
}

std::string SceneDocument::effectiveText() const {
  std::ostringstream out;
  out << table_;
  return out.str() + "\n";
}

void SceneDocument::markOverride(const toml::node& node, const std::string& assignment) {
  overrides_[&node] = assignment;
  if (const auto* t = node.as_table()) {
    for (const auto& [k, v] : *t) markOverride(v, assignment);
  } else if (const auto* a = node.as_array()) {
    for (const auto& v : *a) markOverride(v, assignment);
  }
}

const std::string* SceneDocument::overrideOf(const toml::node* node) const {
  const auto it = overrides_.find(node);
  return it == overrides_.end() ? nullptr : &it->second;
}

std::string SceneDocument::locate(const toml::node& node) const {
  if (const std::string* a = overrideOf(&node)) return file_.string() + " (--set " + *a + ")";
  const auto& b = node.source().begin;
  if (b.line == 0) return file_.string();
  return file_.string() + ":" + std::to_string(b.line) + ":" + std::to_string(b.column);
}

SceneNode SceneDocument::root() const {
  return SceneNode(shared_from_this(), &table_, "");
}

std::vector<std::pair<std::string, std::string>> SceneDocument::askedKeys() const {
  std::vector<std::pair<std::string, std::string>> asked;
  for (const auto& [table, known] : known_) {
    for (const auto& key : known.keys) asked.emplace_back(known.path, key);
  }
  return asked;
}

void SceneDocument::checkUnknownKeys() const {
  for (const auto& [table, known] : known_) {
    for (const auto& [key, value] : *table) {
      const std::string k(key.str());
      if (known.keys.count(k)) continue;
      std::vector<std::string> valid(known.keys.begin(), known.keys.end());
      const std::string near = closestMatch(k, valid);
      std::string where = known.path.empty() ? "at the top level" : "in [" + known.path + "]";
      std::string list;
      for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
      throw InputError(locate(value) + ": unknown key '" +
                       (known.path.empty() ? k : known.path + "." + k) + "' " + where +
                       (near.empty() ? "" : "; did you mean '" + near + "'?") +
                       " Valid keys: " + list);
    }
  }
}

}  // namespace pecm
