#pragma once
// Scene files: TOML, SI units. Every key a scene may hold is read through Scene/SceneNode, which
// validate type and range, fill defaults into the document (so that the written scene is the
// resolved one) and remember which keys were read. After the whole scene has been built,
// Scene::reject_unknown_keys() reports the first key nobody asked for. Every problem is a
// SceneError whose message is one line naming the file, the key and what is allowed; the front
// end turns it into exit status 2 before any particle is made.
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace msph {

struct SceneKeyInfo;

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A closed or half-open interval for numeric keys.
struct Range {
  double lo = -1e308, hi = 1e308;
  bool lo_open = false, hi_open = false;
  static Range any() { return {}; }
  static Range positive() { return {0.0, 1e308, true, false}; }
  static Range non_negative() { return {0.0, 1e308, false, false}; }
  static Range closed(double a, double b) { return {a, b, false, false}; }
  static Range open_closed(double a, double b) { return {a, b, true, false}; }
  bool contains(double v) const;
  std::string describe() const;
};

class Scene;

// A table of the scene (the root, a named table, or one element of an array of tables).
class SceneNode {
 public:
  SceneNode(Scene* scene, toml::table* table, std::string path)
      : scene_(scene), table_(table), path_(std::move(path)) {}

  const std::string& path() const { return path_; }
  std::string key_path(const std::string& key) const;
  bool has(const std::string& key) const;

  double number(const std::string& key, Range r = Range::any()) const;
  double number(const std::string& key, double def, Range r = Range::any()) const;
  std::int64_t integer(const std::string& key, std::int64_t lo, std::int64_t hi) const;
  std::int64_t integer(const std::string& key, std::int64_t def, std::int64_t lo,
                       std::int64_t hi) const;
  bool boolean(const std::string& key, bool def) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& def) const;
  // A string restricted to a list of choices.
  std::string choice(const std::string& key, const std::vector<std::string>& allowed) const;
  std::string choice(const std::string& key, const std::string& def,
                     const std::vector<std::string>& allowed) const;
  // A fixed-length array of numbers (length n).
  std::vector<double> vector(const std::string& key, std::size_t n, Range r = Range::any()) const;
  std::vector<double> vector(const std::string& key, std::size_t n, const std::vector<double>& def,
                             Range r = Range::any()) const;
  std::vector<bool> bool_vector(const std::string& key, std::size_t n,
                                const std::vector<bool>& def) const;
  // An array of strings of any length (empty allowed); `def` when absent.
  std::vector<std::string> string_list(const std::string& key, const std::vector<std::string>& def) const;

  // Sub-tables. table() requires it; optional_table() returns nothing when absent.
  SceneNode table(const std::string& key) const;
  std::optional<SceneNode> optional_table(const std::string& key) const;
  // Creates an empty table if absent, so defaults read below it show in the resolved scene.
  SceneNode table_or_empty(const std::string& key) const;
  // Elements of an array of tables ([[key]]); empty when absent.
  std::vector<SceneNode> array_of_tables(const std::string& key) const;
  // Keys of a table whose entries are themselves tables (e.g. [materials.steel], [materials.glass]).
  std::vector<std::string> child_tables() const;

  // Marks every key of this table as read (for a model switched off with type = "none", whose
  // parameters, e.g. from a preset, stay in the resolved scene unused).
  void accept_all() const;

  // Throws a SceneError naming this node's key.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  toml::node* get(const std::string& key) const;
  void record(const std::string& key, const SceneKeyInfo& info) const;
  template <class T>
  void set_default(const std::string& key, T value) const;
  Scene* scene_;
  toml::table* table_;
  std::string path_;
};

class Scene {
 public:
  // Parses a file; syntax errors become SceneError with file and line.
  static Scene from_file(const std::string& file);
  static Scene from_string(const std::string& text, const std::string& name);

  // Applies "key.path=value" (value parsed as a TOML value; a bare word is taken as a string).
  // Array elements are addressed by number: bodies.0.velocity=[10.0].
  void set(const std::string& assignment);

  // Replaces each table under [materials] that names `preset = "NAME"` by the parameter set
  // library_dir/NAME.toml with the scene's own keys laid over it (the scene wins, key by key,
  // also inside sub-tables). Call after set(); the preset name stays in the resolved scene.
  void resolve_presets(const std::string& library_dir);

  SceneNode root();
  const std::string& file() const { return file_; }

  // Throws a SceneError for the first key that no reader asked for.
  void reject_unknown_keys() const;

  // The resolved scene (after --set and with every default filled in) as TOML text.
  std::string resolved_text() const;
  // FNV-1a 64-bit hash of resolved_text(), hex.
  std::string resolved_hash() const;
  // The same hash of a resolved scene given as text (a checkpoint's, a run folder's scene.toml):
  // parsed and printed as resolved_hash() prints, so it equals the hash of the scene that wrote it.
  // Throws SceneError if the text does not parse.
  static std::string resolved_hash_of(const std::string& text, const std::string& name);

  // How this resolved scene differs, value by value, from an earlier resolved scene (TOML text,
  // e.g. the one a checkpoint holds). Values are compared as TOML text at their key paths
  // (arrays of tables by element number: bodies.0.spacing). Throws SceneError if `earlier` does
  // not parse.
  struct KeyChange {
    std::string key;
    std::optional<std::string> earlier, now;  // absent on that side: nullopt
    bool defaulted_now = false;               // `now` is a default this scene filled in (not set by the scene)
  };
  std::vector<KeyChange> changes_since(const std::string& earlier, const std::string& earlier_name) const;

  [[noreturn]] void fail(const std::string& key_path, const std::string& what) const;

 private:
  friend class SceneNode;
  void mark_used(const std::string& table_path, const std::string& key);
  std::string file_;
  toml::table doc_;
  std::map<std::string, std::set<std::string>> used_;  // table path -> keys read
  std::set<std::string> defaulted_;                     // key paths filled in by their defaults
};

}  // namespace msph
