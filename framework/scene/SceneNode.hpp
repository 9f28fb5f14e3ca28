#pragma once
// Checked access to one table of a scene file. Every key asked for is recorded as valid for its
// table, so after a scene has been built every key nobody asked for is reported as unknown, with
// the closest valid key as a suggestion. Errors name the file, line, column and dotted key.
#include <filesystem>
#include <initializer_list>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace pecm {

class SceneDocument;

class SceneNode {
 public:
  SceneNode(std::shared_ptr<const SceneDocument> doc, const toml::table* table, std::string path);

  // Dotted path of this table inside the scene ("run", "matter.1.eos"); empty for the root.
  const std::string& path() const { return path_; }
  std::string keyPath(std::string_view key) const;

  bool has(std::string_view key) const;
  // True if the key is present and holds a table.
  bool isTable(std::string_view key) const;

  double number(std::string_view key) const;
  double number(std::string_view key, double fallback) const;
  // A number > 0 (or >= 0 with allowZero).
  double positive(std::string_view key) const;
  double positive(std::string_view key, double fallback, bool allowZero = false) const;
  // A required number >= 0.
  double nonNegative(std::string_view key) const;
  long integer(std::string_view key, long fallback) const;
  bool boolean(std::string_view key, bool fallback) const;
  std::string string(std::string_view key) const;
  std::string string(std::string_view key, std::string_view fallback) const;
  // A string that must be one of `valid`.
  std::string choice(std::string_view key, std::string_view fallback,
                     std::initializer_list<std::string_view> valid) const;
  std::vector<double> numbers(std::string_view key) const;
  std::vector<std::string> strings(std::string_view key) const;  // empty when absent
  // A string or an array of strings; a single string is returned as one element.
  std::vector<std::string> stringOrStrings(std::string_view key) const;

  // The keys of this table, in file order (not marked as valid: reading a key does that).
  std::vector<std::string> keys() const;
  SceneNode table(std::string_view key) const;
  std::optional<SceneNode> optionalTable(std::string_view key) const;
  std::vector<SceneNode> tableArray(std::string_view key) const;

  // "file:line:column" of a key (of this table when key is empty), or "--set KEY" for overrides.
  std::string location(std::string_view key = {}) const;
  [[noreturn]] void fail(std::string_view key, const std::string& what) const;
  // TOML text of this table on one line, e.g. for describing an EOS in the output file.
  std::string text() const;
  const SceneDocument& document() const { return *doc_; }

 private:
  const toml::node* find(std::string_view key) const;
  const toml::node& require(std::string_view key) const;
  void markKnown(std::string_view key) const;

  std::shared_ptr<const SceneDocument> doc_;
  const toml::table* table_;
  std::string path_;
};

// A parsed scene file: the TOML tree with command-line overrides applied, and the record of the
// keys that the code asked for.
class SceneDocument : public std::enable_shared_from_this<SceneDocument> {
 public:
  // Parses `file` and applies `--set KEY=VALUE` overrides; throws InputError on bad TOML.
  static std::shared_ptr<SceneDocument> load(const std::filesystem::path& file,
                                             const std::vector<std::string>& overrides = {});
  static std::shared_ptr<SceneDocument> fromString(const std::string& text,
                                                   const std::filesystem::path& name,
                                                   const std::vector<std::string>& overrides = {});

  SceneNode root() const;
  // Throws InputError naming the first key that no part of the program asked for.
  void checkUnknownKeys() const;
  // Every (table path, key) the program asked for so far, present in the scene or not.
  std::vector<std::pair<std::string, std::string>> askedKeys() const;

  const std::filesystem::path& file() const { return file_; }
  // The scene file a result comes from and its text as read (what output files record): this
  // document's own unless set (a restart from a recorded scene keeps its first run's).
  const std::string& originFile() const { return originFile_; }
  const std::string& originText() const { return originText_; }
  void setOrigin(std::string file, std::string text) {
    originFile_ = std::move(file);
    originText_ = std::move(text);
  }
  // The name output files take (DIR/<stem>.h5): the file's stem unless set.
  const std::string& stem() const { return stem_; }
  void setStem(std::string stem) { stem_ = std::move(stem); }
  // The file's text as read, before any override.
  const std::string& text() const { return text_; }
  // The scene the run sees, overrides applied, as TOML text (every number to 17 digits, so it
  // parses back to the same doubles): what output files record as the effective scene.
  std::string effectiveText() const;
  // The `--set KEY=VALUE` assignments applied, in order.
  const std::vector<std::string>& overrides() const { return overrideList_; }
  // The `--set KEY=VALUE` that put `node` (or the table or array holding it) into the scene,
  // or null for a node of the file.
  const std::string* overrideOf(const toml::node* node) const;
  // "file:line:column" of a node of the file, "file (--set KEY=VALUE)" of an override's.
  std::string locate(const toml::node& node) const;

 private:
  friend class SceneNode;
  void applyOverride(const std::string& assignment);
  void markOverride(const toml::node& node, const std::string& assignment);

  toml::table table_;
  std::filesystem::path file_;
  std::string stem_;
  std::string originFile_, originText_;
  std::string text_;
  struct Known {
    std::string path;
    std::set<std::string, std::less<>> keys;
  };
  mutable std::map<const toml::table*, Known> known_;
  std::map<const toml::node*, std::string> overrides_;
  std::vector<std::string> overrideList_;
};

// Edit distance, for "did you mean" suggestions.
std::size_t editDistance(std::string_view a, std::string_view b);
// The closest of `candidates` to `word` (case-insensitive: "SPH" finds "sph"), or empty if none
// is close.
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace pecm
