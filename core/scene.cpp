#include "core/scene.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "core/scene_schema.hpp"

namespace msph {

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + v[i];
  return s;
}

std::string join(const std::set<std::string>& v) {
  return join(std::vector<std::string>(v.begin(), v.end()));
}

// The kind of a value, with its article ("a string", "an integer").
const char* type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date/time";
  }
}

std::optional<double> as_number(const toml::node& n) {
  if (auto v = n.value_exact<double>()) return *v;
  if (auto v = n.value_exact<std::int64_t>()) return static_cast<double>(*v);
  return std::nullopt;
}

std::string num(double v) { return fmt::format("{:g}", v); }

}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string Range::describe() const {
  const bool has_lo = lo > -1e307, has_hi = hi < 1e307;
  if (has_lo && has_hi)
    return fmt::format("a number in {}{}, {}{}", lo_open ? "(" : "[", num(lo), num(hi),
                       hi_open ? ")" : "]");
  if (has_lo) return fmt::format("a number {} {}", lo_open ? ">" : ">=", num(lo));
  if (has_hi) return fmt::format("a number {} {}", hi_open ? "<" : "<=", num(hi));
  return "a finite number";
}

// ---------------------------------------------------------------------------------------------
// SceneNode

std::string SceneNode::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

bool SceneNode::has(const std::string& key) const { return table_->contains(key); }

toml::node* SceneNode::get(const std::string& key) const {
  scene_->mark_used(path_, key);
  return table_->get(key);
}

void SceneNode::record(const std::string& key, const SceneKeyInfo& info) const {
  SceneSchema::global().record(key_path(key), info);
}

void SceneNode::fail(const std::string& key, const std::string& what) const {
  scene_->fail(key_path(key), what);
}

template <class T>
void SceneNode::set_default(const std::string& key, T value) const {
  table_->insert_or_assign(key, std::move(value));
  scene_->defaulted_.insert(key_path(key));
}

double SceneNode::number(const std::string& key, Range r) const {
  record(key, {"number", "", r.describe()});
  toml::node* n = get(key);
  if (!n) fail(key, "missing required value; expected " + r.describe());
  auto v = as_number(*n);
  if (!v) fail(key, fmt::format("expected {}, got {}", r.describe(), type_name(*n)));
  if (!r.contains(*v)) fail(key, fmt::format("value {} out of range; expected {}", num(*v), r.describe()));
  return *v;
}

double SceneNode::number(const std::string& key, double def, Range r) const {
  record(key, {"number", num(def), r.describe()});
  if (!has(key)) {
    get(key);
    set_default(key, def);
    return def;
  }
  return number(key, r);
}

std::int64_t SceneNode::integer(const std::string& key, std::int64_t lo, std::int64_t hi) const {
  record(key, {"integer", "", fmt::format("[{}, {}]", lo, hi)});
  toml::node* n = get(key);
  const std::string allowed = fmt::format("an integer in [{}, {}]", lo, hi);
  if (!n) fail(key, "missing required value; expected " + allowed);
  auto v = n->value_exact<std::int64_t>();
  if (!v) fail(key, fmt::format("expected {}, got {}", allowed, type_name(*n)));
  if (*v < lo || *v > hi) fail(key, fmt::format("value {} out of range; expected {}", *v, allowed));
  return *v;
}

std::int64_t SceneNode::integer(const std::string& key, std::int64_t def, std::int64_t lo,
                                std::int64_t hi) const {
  record(key, {"integer", std::to_string(def), fmt::format("[{}, {}]", lo, hi)});
  if (!has(key)) {
    get(key);
    set_default(key, def);
    return def;
  }
  return integer(key, lo, hi);
}

bool SceneNode::boolean(const std::string& key, bool def) const {
  record(key, {"boolean", def ? "true" : "false", "true, false"});
  if (!has(key)) {
    get(key);
    set_default(key, def);
    return def;
  }
  toml::node* n = get(key);
  auto v = n->value_exact<bool>();
  if (!v) fail(key, fmt::format("expected true or false, got {}", type_name(*n)));
  return *v;
}

std::string SceneNode::string(const std::string& key) const {
  record(key, {"string", "", ""});
  toml::node* n = get(key);
  if (!n) fail(key, "missing required value; expected a string");
  auto v = n->value_exact<std::string>();
  if (!v) fail(key, fmt::format("expected a string, got {}", type_name(*n)));
  return *v;
}

std::string SceneNode::string(const std::string& key, const std::string& def) const {
  record(key, {"string", def.empty() ? "\"\"" : def, ""});
  if (!has(key)) {
    get(key);
    set_default(key, def);
    return def;
  }
  return string(key);
}

std::string SceneNode::choice(const std::string& key, const std::vector<std::string>& allowed) const {
  record(key, {"choice", "", join(allowed)});
  toml::node* n = get(key);
  const std::string what = "one of: " + join(allowed);
  if (!n) fail(key, "missing required value; expected " + what);
  auto v = n->value_exact<std::string>();
  if (!v) fail(key, fmt::format("expected a string, {}; got {}", what, type_name(*n)));
  for (const auto& a : allowed)
    if (a == *v) return *v;
  fail(key, fmt::format("unknown value '{}'; allowed: {}", *v, join(allowed)));
}

std::string SceneNode::choice(const std::string& key, const std::string& def,
                              const std::vector<std::string>& allowed) const {
  record(key, {"choice", def, join(allowed)});
  if (!has(key)) {
    get(key);
    set_default(key, def);
    return def;
  }
  return choice(key, allowed);
}

std::vector<double> SceneNode::vector(const std::string& key, std::size_t n, Range r) const {
  record(key, {"array", "", fmt::format("{} numbers, each {}", n, r.describe())});
  toml::node* node = get(key);
  const std::string what = fmt::format("an array of {} numbers, each {}", n, r.describe());
  if (!node) fail(key, "missing required value; expected " + what);
  const toml::array* arr = node->as_array();
  if (!arr) fail(key, fmt::format("expected {}, got {}", what, type_name(*node)));
  if (arr->size() != n) fail(key, fmt::format("expected {}, got {} elements", what, arr->size()));
  std::vector<double> out;
  for (const auto& e : *arr) {
    auto v = as_number(e);
    if (!v || !r.contains(*v)) fail(key, "expected " + what);
    out.push_back(*v);
  }
  return out;
}

std::vector<double> SceneNode::vector(const std::string& key, std::size_t n,
                                      const std::vector<double>& def, Range r) const {
  record(key, {"array", fmt::format("[{}]", fmt::join(def, ", ")), fmt::format("{} numbers, each {}", n, r.describe())});
  if (!has(key)) {
    get(key);
    toml::array a;
    for (double d : def) a.push_back(d);
    set_default(key, std::move(a));
    return def;
  }
  return vector(key, n, r);
}

std::vector<bool> SceneNode::bool_vector(const std::string& key, std::size_t n,
                                         const std::vector<bool>& def) const {
  record(key, {"array", "", fmt::format("{} booleans", n)});
  if (!has(key)) {
    get(key);
    toml::array a;
    for (bool d : def) a.push_back(d);
    set_default(key, std::move(a));
    return def;
  }
  toml::node* node = get(key);
  const std::string what = fmt::format("an array of {} booleans", n);
  const toml::array* arr = node->as_array();
  if (!arr || arr->size() != n) fail(key, "expected " + what);
  std::vector<bool> out;
  for (const auto& e : *arr) {
    auto v = e.value_exact<bool>();
    if (!v) fail(key, "expected " + what);
    out.push_back(*v);
  }
  return out;
}

std::vector<std::string> SceneNode::string_list(const std::string& key,
                                               const std::vector<std::string>& def) const {
  record(key, {"array", "", "strings"});
  if (!has(key)) {
    get(key);
    toml::array a;
    for (const auto& d : def) a.push_back(d);
    set_default(key, std::move(a));
    return def;
  }
  const toml::array* arr = get(key)->as_array();
  if (!arr) fail(key, "expected an array of strings");
  std::vector<std::string> out;
  for (const auto& e : *arr) {
    auto v = e.value_exact<std::string>();
    if (!v) fail(key, "expected an array of strings");
    out.push_back(*v);
  }
  return out;
}

SceneNode SceneNode::table(const std::string& key) const {
  toml::node* n = get(key);
  if (!n) fail(key, "missing required table");
  toml::table* t = n->as_table();
  if (!t) fail(key, fmt::format("expected a table, got {}", type_name(*n)));
  return SceneNode(scene_, t, key_path(key));
}

std::optional<SceneNode> SceneNode::optional_table(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return table(key);
}

SceneNode SceneNode::table_or_empty(const std::string& key) const {
  if (!has(key)) table_->insert_or_assign(key, toml::table{});
  return table(key);
}

std::vector<SceneNode> SceneNode::array_of_tables(const std::string& key) const {
  std::vector<SceneNode> out;
  toml::node* n = get(key);
  if (!n) return out;
  toml::array* arr = n->as_array();
  if (!arr) fail(key, fmt::format("expected an array of tables ([[{}]]), got {}", key, type_name(*n)));
  for (std::size_t i = 0; i < arr->size(); ++i) {
    toml::table* t = arr->get(i)->as_table();
    if (!t) fail(key, fmt::format("element {} is not a table", i));
    out.emplace_back(scene_, t, fmt::format("{}.{}", key_path(key), i));
  }
  return out;
}

void SceneNode::accept_all() const {
  for (auto&& [k, v] : *table_) scene_->mark_used(path_, std::string(k.str()));
}

std::vector<std::string> SceneNode::child_tables() const {
  std::vector<std::string> out;
  for (auto&& [k, v] : *table_) {
    if (v.is_table()) out.emplace_back(k.str());
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Scene

Scene Scene::from_file(const std::string& file) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw SceneError(fmt::format("{}: is a directory; expected a scene file (TOML)", file));
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  if (!in)
    throw SceneError(fmt::format("{}: cannot open the scene file ({}); expected a readable TOML file", file,
                                 errno ? std::strerror(errno) : "unknown reason"));
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw SceneError(fmt::format("{}: cannot read the scene file", file));
  return from_string(ss.str(), file);
}

Scene Scene::from_string(const std::string& text, const std::string& name) {
  Scene s;
  s.file_ = name;
  try {
    s.doc_ = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw SceneError(fmt::format("{}:{}:{}: TOML syntax error: {}", name, e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
  return s;
}

void Scene::fail(const std::string& key_path, const std::string& what) const {
  throw SceneError(fmt::format("{}: key '{}': {}", file_, key_path, what));
}

void Scene::mark_used(const std::string& table_path, const std::string& key) {
  used_[table_path].insert(key);
}

void Scene::set(const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw SceneError(fmt::format("{}: --set '{}': expected key.path=value", file_, assignment));
  const std::string path = assignment.substr(0, eq);
  const std::string value_text = assignment.substr(eq + 1);

  // The value: any TOML value; a bare word that is not valid TOML is taken as a string.
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value_text);
  } catch (const toml::parse_error&) {
    parsed = toml::table{};
    parsed.insert("v", value_text);
  }

  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  if (path.back() == '.' || std::any_of(parts.begin(), parts.end(), [](const std::string& p) { return p.empty(); }))
    throw SceneError(fmt::format("{}: --set '{}': empty part in the key path; expected key.path=value", file_,
                                 assignment));

  toml::node* cur = &doc_;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& p = parts[i];
    if (toml::table* t = cur->as_table()) {
      if (!t->contains(p)) t->insert(p, toml::table{});
      cur = t->get(p);
    } else if (toml::array* a = cur->as_array()) {
      std::size_t idx = 0;
      try {
        idx = std::stoul(p);
      } catch (...) {
        fail(path, "--set: array elements are addressed by number (e.g. bodies.0.velocity)");
      }
      if (idx >= a->size()) fail(path, fmt::format("--set: index {} beyond the {} elements", idx, a->size()));
      cur = a->get(idx);
    } else {
      fail(path, "--set: '" + p + "' is not a table");
    }
  }
  toml::table* t = cur->as_table();
  if (!t) fail(path, "--set: the parent of the key is not a table");
  t->insert_or_assign(parts.back(), *parsed.get("v"));
}

namespace {
// Lays `over` onto `base`, recursing into tables present in both.
void merge_into(toml::table& base, const toml::table& over) {
  for (auto&& [k, v] : over) {
    toml::node* b = base.get(k);
    if (b && b->is_table() && v.is_table()) merge_into(*b->as_table(), *v.as_table());
    else base.insert_or_assign(k, v);
  }
}
}  // namespace

void Scene::resolve_presets(const std::string& library_dir) {
  toml::table* mats = doc_.get_as<toml::table>("materials");
  if (!mats) return;
  for (auto&& [name, node] : *mats) {
    toml::table* t = node.as_table();
    if (!t || !t->contains("preset")) continue;
    const std::string key = "materials." + std::string(name.str()) + ".preset";
    auto preset = t->get("preset")->value_exact<std::string>();
    if (!preset) fail(key, "expected the name of a parameter set (a string)");
    const std::string path = library_dir + "/" + *preset + ".toml";
    const bool plain_name = !preset->empty() && std::all_of(preset->begin(), preset->end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
    std::error_code ec;
    if (!plain_name || !std::filesystem::is_regular_file(path, ec)) {
      std::vector<std::string> names;
      for (const auto& e : std::filesystem::directory_iterator(library_dir, ec))
        if (e.path().extension() == ".toml") names.push_back(e.path().stem().string());
      std::sort(names.begin(), names.end());
      fail(key, fmt::format("unknown parameter set '{}'; allowed: {}", *preset, join(names)));
    }
    toml::table base;
    try {
      base = toml::parse_file(path);
    } catch (const toml::parse_error& e) {
      fail(key, fmt::format("cannot read parameter set '{}' ({}): {}", *preset, path, e.description()));
    }
    merge_into(base, *t);
    *t = std::move(base);
    mark_used("materials." + std::string(name.str()), "preset");
  }
}

SceneNode Scene::root() { return SceneNode(this, &doc_, ""); }

namespace {
void find_unknown(const toml::table& t, const std::string& path,
                  const std::map<std::string, std::set<std::string>>& used, const Scene& scene) {
  auto it = used.find(path);
  static const std::set<std::string> none;
  const std::set<std::string>& keys = it == used.end() ? none : it->second;
  for (auto&& [k, v] : t) {
    const std::string key(k.str());
    const std::string kp = path.empty() ? key : path + "." + key;
    if (!keys.count(key)) {
      scene.fail(kp, keys.empty() ? "unknown key (nothing is read from this table)"
                                  : "unknown key; allowed here: " + join(keys));
    }
    if (const toml::table* sub = v.as_table()) {
      find_unknown(*sub, kp, used, scene);
    } else if (const toml::array* arr = v.as_array()) {
      for (std::size_t i = 0; i < arr->size(); ++i)
        if (const toml::table* e = arr->get(i)->as_table())
          find_unknown(*e, fmt::format("{}.{}", kp, i), used, scene);
    }
  }
}
}  // namespace

void Scene::reject_unknown_keys() const { find_unknown(doc_, "", used_, *this); }

std::string Scene::resolved_text() const {
  std::stringstream ss;
  ss << "# resolved scene (from " << file_ << ", with overrides and defaults)\n" << doc_ << "\n";
  return ss.str();
}

namespace {
std::string fnv1a_of_printed(const toml::table& doc) {
  std::stringstream ss;
  ss << doc;
  const std::string s = ss.str();
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

toml::table parse_resolved(const std::string& text, const std::string& name) {
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw SceneError(fmt::format("{}:{}:{}: TOML syntax error: {}", name, e.source().begin.line,
                                 e.source().begin.column, e.description()));
  }
}
}  // namespace

std::string Scene::resolved_hash() const { return fnv1a_of_printed(doc_); }

std::string Scene::resolved_hash_of(const std::string& text, const std::string& name) {
  return fnv1a_of_printed(parse_resolved(text, name));
}

namespace {
// Every value of a table by key path, as TOML text; tables and arrays of tables are walked.
void flatten(const toml::table& t, const std::string& path, std::map<std::string, std::string>& out) {
  for (auto&& [k, v] : t) {
    const std::string kp = path.empty() ? std::string(k.str()) : path + "." + std::string(k.str());
    if (const toml::table* sub = v.as_table()) {
      flatten(*sub, kp, out);
    } else if (const toml::array* arr = v.as_array(); arr && arr->is_array_of_tables()) {
      for (std::size_t i = 0; i < arr->size(); ++i) flatten(*arr->get(i)->as_table(), fmt::format("{}.{}", kp, i), out);
    } else {
      std::stringstream ss;
      v.visit([&](const auto& x) { ss << x; });
      out[kp] = ss.str();
    }
  }
}
}  // namespace

std::vector<Scene::KeyChange> Scene::changes_since(const std::string& earlier, const std::string& earlier_name) const {
  const toml::table old = parse_resolved(earlier, earlier_name);
  std::map<std::string, std::string> a, b;
  flatten(old, "", a);
  flatten(doc_, "", b);
  std::vector<KeyChange> out;
  for (const auto& [k, v] : a) {
    auto it = b.find(k);
    if (it == b.end()) out.push_back({k, v, std::nullopt, false});
    else if (it->second != v) out.push_back({k, v, it->second, defaulted_.count(k) > 0});
  }
  for (const auto& [k, v] : b)
    if (!a.count(k)) out.push_back({k, std::nullopt, v, defaulted_.count(k) > 0});
  return out;
}

}  // namespace msph
