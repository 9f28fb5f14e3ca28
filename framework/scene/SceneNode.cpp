#include "framework/scene/SceneNode.hpp"

#include <cctype>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "framework/base/Errors.hpp"

namespace pecm {

namespace {

std::string typeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    default:
      return "a date/time";
  }
}

std::string joinSorted(std::vector<std::string> names) {
  std::sort(names.begin(), names.end());
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
  auto lower = [](std::string_view w) {
    std::string out(w);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
  };
  const std::string key = lower(word);
  std::string best;
  std::size_t bestDistance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(key, lower(c));
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

// ---------------------------------------------------------------------------------------------
SceneNode::SceneNode(std::shared_ptr<const SceneDocument> doc, const toml::table* table,
                     std::string path)
    : doc_(std::move(doc)), table_(table), path_(std::move(path)) {
  auto& known = doc_->known_[table_];
  known.path = path_;
}

std::string SceneNode::keyPath(std::string_view key) const {
  if (path_.empty()) return std::string(key);
  if (key.empty()) return path_;
  return path_ + "." + std::string(key);
}

void SceneNode::markKnown(std::string_view key) const {
  auto& keys = doc_->known_[table_].keys;
  if (keys.find(key) == keys.end()) keys.emplace(key);
}

const toml::node* SceneNode::find(std::string_view key) const {
  markKnown(key);
  return table_->get(key);
}

const toml::node& SceneNode::require(std::string_view key) const {
  const toml::node* n = find(key);
  if (!n) {
    const std::string where = path_.empty() ? "the scene" : "[" + path_ + "]";
    // A misspelt key is the likelier mistake: name it first ("t_ned" for "t_end").
    const auto& known = doc_->known_[table_].keys;
    for (const auto& [k, v] : *table_) {
      const std::string present(k.str());
      if (known.count(present) || present.size() < 3 || key.size() < 3 ||
          closestMatch(present, {std::string(key)}).empty()) {
        continue;
      }
      throw InputError(doc_->locate(v) + ": unknown key '" + keyPath(present) + "' in " + where +
                       "; did you mean '" + std::string(key) + "'? (the required key '" +
                       keyPath(key) + "' is missing)");
    }
    throw InputError(location() + ": missing required key '" + keyPath(key) + "' in " + where);
  }
  return *n;
}

std::string SceneNode::location(std::string_view key) const {
  const toml::node* n = key.empty() ? static_cast<const toml::node*>(table_) : table_->get(key);
  if (n) return doc_->locate(*n);
  return doc_->file().string();
}

void SceneNode::fail(std::string_view key, const std::string& what) const {
  throw InputError(location(key) + ": " + keyPath(key) + ": " + what);
}

bool SceneNode::has(std::string_view key) const {
  return find(key) != nullptr;
}

bool SceneNode::isTable(std::string_view key) const {
  const toml::node* n = find(key);
  return n && n->is_table();
}

double SceneNode::number(std::string_view key) const {
  const toml::node& n = require(key);
  if (auto v = n.value<double>(); v && (n.is_floating_point() || n.is_integer())) return *v;
  fail(key, "expected a number, got " + typeName(n));
}

double SceneNode::number(std::string_view key, double fallback) const {
  return has(key) ? number(key) : fallback;
}

double SceneNode::positive(std::string_view key) const {
  const double v = number(key);
  if (!(v > 0.0)) fail(key, "must be > 0 (got " + std::to_string(v) + ")");
  return v;
}

double SceneNode::positive(std::string_view key, double fallback, bool allowZero) const {
  if (!has(key)) return fallback;
  const double v = number(key);
  if (allowZero ? !(v >= 0.0) : !(v > 0.0)) {
    fail(key, std::string("must be ") + (allowZero ? ">= 0" : "> 0") + " (got " +
                  std::to_string(v) + ")");
  }
  return v;
}

double SceneNode::nonNegative(std::string_view key) const {
  const double v = number(key);
  if (!(v >= 0.0)) fail(key, "must be >= 0 (got " + std::to_string(v) + ")");
  return v;
}

long SceneNode::integer(std::string_view key, long fallback) const {
  const toml::node* n = find(key);
  if (!n) return fallback;
  if (!n->is_integer()) fail(key, "expected an integer, got " + typeName(*n));
  return static_cast<long>(*n->value<std::int64_t>());
}

bool SceneNode::boolean(std::string_view key, bool fallback) const {
  const toml::node* n = find(key);
  if (!n) return fallback;
  if (!n->is_boolean()) fail(key, "expected true or false, got " + typeName(*n));
  return *n->value<bool>();
}

std::string SceneNode::string(std::string_view key) const {
  const toml::node& n = require(key);
  if (!n.is_string()) fail(key, "expected a string, got " + typeName(n));
  return *n.value<std::string>();
}

std::string SceneNode::string(std::string_view key, std::string_view fallback) const {
  return has(key) ? string(key) : std::string(fallback);
}

std::string SceneNode::choice(std::string_view key, std::string_view fallback,
                              std::initializer_list<std::string_view> valid) const {
  const std::string v = string(key, fallback);
  std::vector<std::string> names(valid.begin(), valid.end());
  if (std::find(names.begin(), names.end(), v) != names.end()) return v;
  const std::string near = closestMatch(v, names);
  fail(key, "unknown value \"" + v + "\"" +
                (near.empty() ? "" : "; did you mean \"" + near + "\"?") +
                " Valid values: " + joinSorted(names));
}

std::vector<double> SceneNode::numbers(std::string_view key) const {
  const toml::node& n = require(key);
  const toml::array* arr = n.as_array();
  if (!arr) fail(key, "expected an array of numbers, got " + typeName(n));
  std::vector<double> out;
  for (const auto& el : *arr) {
    if (!el.is_number()) fail(key, "expected an array of numbers, found " + typeName(el));
    out.push_back(*el.value<double>());
  }
  return out;
}

std::vector<std::string> SceneNode::keys() const {
  std::vector<std::string> out;
  for (const auto& [key, value] : *table_) out.emplace_back(key.str());
  return out;
}

std::vector<std::string> SceneNode::strings(std::string_view key) const {
  const toml::node* n = find(key);
  if (!n) return {};
  const toml::array* arr = n->as_array();
  if (!arr) fail(key, "expected an array of strings, got " + typeName(*n));
  std::vector<std::string> out;
  for (const auto& el : *arr) {
    if (!el.is_string()) fail(key, "expected an array of strings, found " + typeName(el));
    out.push_back(*el.value<std::string>());
  }
  return out;
}

std::vector<std::string> SceneNode::stringOrStrings(std::string_view key) const {
  const toml::node* n = find(key);
  if (!n) return {};
  if (n->is_string()) return {*n->value<std::string>()};
  return strings(key);
}

SceneNode SceneNode::table(std::string_view key) const {
  const toml::node& n = require(key);
  if (!n.is_table()) fail(key, "expected a table, got " + typeName(n));
  return SceneNode(doc_, n.as_table(), keyPath(key));
}

std::optional<SceneNode> SceneNode::optionalTable(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  return table(key);
}

std::vector<SceneNode> SceneNode::tableArray(std::string_view key) const {
  const toml::node* n = find(key);
  if (!n) return {};
  const toml::array* arr = n->as_array();
  if (!arr)
    fail(key, "expected an array of tables ([[" + keyPath(key) + "]]), got " + typeName(*n));
  std::vector<SceneNode> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const toml::table* t = (*arr)[i].as_table();
    if (!t) fail(key, "expected an array of tables, found " + typeName((*arr)[i]));
    out.emplace_back(doc_, t, keyPath(key) + "." + std::to_string(i));
  }
  return out;
}

std::string SceneNode::text() const {
  std::ostringstream s;
  s << toml::toml_formatter(*table_,
                            toml::toml_formatter::default_flags & ~toml::format_flags::indentation);
  std::string out = s.str();
  std::replace(out.begin(), out.end(), '\n', ' ');
  return out;
}

}  // namespace pecm
