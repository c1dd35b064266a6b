// SPDX-License-Identifier: BSD-3-Clause
#include <railvib/study/document.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include <railvib/core/keys.hpp>
#include <railvib/io/provenance.hpp>

namespace railvib::study {
namespace fs = std::filesystem;

struct Document::Impl {
  toml::table root;
  std::map<const toml::table*, std::set<std::string>> used;
  std::map<const toml::node*, std::string> overridden;  // node -> "--set key"
};

namespace {

const toml::table* as_table(const void* p) { return static_cast<const toml::table*>(p); }

SourceLocation location_of(const Document::Impl& impl, const std::string& file, const toml::node* node) {
  if (node == nullptr) return {file, 0, 0};
  if (auto it = impl.overridden.find(node); it != impl.overridden.end()) return {it->second, 0, 0};
  const auto& src = node->source();
  return {file, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column)};
}

// Messages point at the key (where a user looks), not at its value.
SourceLocation key_location(const Document::Impl& impl, const std::string& file, const toml::key& key,
                            const toml::node* value) {
  if (auto it = impl.overridden.find(value); it != impl.overridden.end()) return {it->second, 0, 0};
  const auto& src = key.source();
  if (src.begin.line == 0) return location_of(impl, file, value);
  return {file, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column)};
}

std::string type_name(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a float";
    case toml::node_type::boolean: return "a boolean";
    default: return "a date/time";
  }
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void apply_override(Document::Impl& impl, const std::string& assignment) {
  const auto eq = assignment.find('=');
  const SourceLocation where{"--set " + assignment, 0, 0};
  if (eq == std::string::npos || eq == 0) {
    throw InputError(where, "", "expected key=value, e.g. --set track.sleepers=80");
  }
  std::string key = assignment.substr(0, eq);
  std::string value = assignment.substr(eq + 1);
  std::vector<std::string> parts;
  {
    std::stringstream ss(key);
    std::string p;
    while (std::getline(ss, p, '.')) {
      if (p.empty()) throw InputError(where, key, "empty component in dotted key");
      parts.push_back(p);
    }
  }
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed = toml::table{};
    parsed.insert("v", value);  // a bare word is a string
  }
  toml::table* t = &impl.root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    toml::node* child = t->get(parts[i]);
    if (child == nullptr) {
      t->insert(parts[i], toml::table{});
      child = t->get(parts[i]);
    }
    if (!child->is_table()) throw InputError(where, key, "'" + parts[i] + "' is not a table");
    t = child->as_table();
  }
  t->insert_or_assign(parts.back(), *parsed.get("v"));
  impl.overridden[t->get(parts.back())] = "--set " + key;
}

}  // namespace

Document::Document() : impl_(std::make_unique<Impl>()) {}
Document::~Document() = default;

std::shared_ptr<Document> Document::parse(const std::string& text, const std::string& name,
                                          const std::vector<std::string>& overrides) {
  std::shared_ptr<Document> doc(new Document());
  doc->file_ = name;
  try {
    doc->impl_->root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    const auto& src = e.source();
    throw InputError({name, static_cast<int>(src.begin.line), static_cast<int>(src.begin.column)}, "",
                     std::string("TOML syntax error: ") + std::string(e.description()));
  }
  for (const auto& o : overrides) apply_override(*doc->impl_, o);
  return doc;
}

std::shared_ptr<Document> Document::load(const fs::path& file, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw InputError({file.string(), 0, 0}, "", "cannot read study file (no such file)");
  std::ifstream in(file);
  if (!in) throw InputError({file.string(), 0, 0}, "", "cannot open study file");
  std::stringstream ss;
  ss << in.rdbuf();
  io::note_input(file);
  return parse(ss.str(), file.string(), overrides);
}

fs::path Document::resolve(const fs::path& p) const {
  const fs::path r = p.is_absolute() ? p : fs::absolute(file_).parent_path() / p;
  io::note_input(r);  // a file the study names (a folder is not noted)
  return r;
}

Table Document::root() const { return Table(shared_from_this(), &impl_->root, ""); }

std::string Document::to_toml() const {
  std::ostringstream s;
  s << toml::toml_formatter(impl_->root) << '\n';
  return s.str();
}

// ---- Table ---------------------------------------------------------------

bool Table::has(const std::string& key) const { return as_table(node_)->contains(key); }

SourceLocation Table::where(const std::string& key) const {
  const auto* t = as_table(node_);
  const auto it = t->find(key);
  if (it == t->end()) return where();
  return key_location(*doc_->impl_, doc_->file_.string(), it->first, &it->second);
}

SourceLocation Table::where() const { return location_of(*doc_->impl_, doc_->file_.string(), as_table(node_)); }

SourceLocation Table::locate(const std::string& path) const {
  const toml::table* t = as_table(node_);
  SourceLocation last = where();
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '.')) {
    if (t == nullptr) break;
    std::string key = part;
    long index = -1;
    if (const auto open = part.find('['); open != std::string::npos && part.back() == ']') {
      key = part.substr(0, open);
      index = std::strtol(part.c_str() + open + 1, nullptr, 10);
    }
    const auto it = t->find(key);
    if (it == t->end()) break;
    last = key_location(*doc_->impl_, doc_->file_.string(), it->first, &it->second);
    const toml::node* n = &it->second;
    if (index >= 0) {
      const auto* arr = n->as_array();
      if (arr == nullptr || static_cast<std::size_t>(index) >= arr->size()) break;
      n = arr->get(static_cast<std::size_t>(index));
      last = location_of(*doc_->impl_, doc_->file_.string(), n);
    }
    t = n->as_table();
  }
  return last;
}

void Table::fail(const std::string& key, const std::string& reason) const {
  throw InputError(where(key), qualified(key), reason);
}

const void* Table::get(const std::string& key) const {
  const toml::node* n = as_table(node_)->get(key);
  if (n != nullptr) doc_->impl_->used[as_table(node_)].insert(key);
  return n;
}

static double node_number(const Table& t, const std::string& key, const toml::node& n) {
  double v = 0;
  if (auto i = n.as_integer()) v = static_cast<double>(i->get());
  else if (auto f = n.as_floating_point()) v = f->get();
  else t.fail(key, "must be a number, got " + type_name(n));
  if (!std::isfinite(v)) t.fail(key, "must be finite");
  return v;
}

double Table::number(const std::string& key) const {
  auto n = static_cast<const toml::node*>(get(key));
  if (n == nullptr) throw InputError(where(), qualified(key), "missing: expected a number");
  return node_number(*this, key, *n);
}
double Table::number_or(const std::string& key, double fallback) const {
  auto n = static_cast<const toml::node*>(get(key));
  return n ? node_number(*this, key, *n) : fallback;
}
std::optional<double> Table::optional_number(const std::string& key) const {
  auto n = static_cast<const toml::node*>(get(key));
  if (!n) return std::nullopt;
  return node_number(*this, key, *n);
}
double Table::positive(const std::string& key) const {
  const double v = number(key);
  if (!(v > 0)) fail(key, "must be > 0 (got " + fmt(v) + ")");
  return v;
}
double Table::positive_or(const std::string& key, double fallback) const {
  if (!has(key)) return fallback;
  return positive(key);
}
double Table::non_negative_or(const std::string& key, double fallback) const {
  const double v = number_or(key, fallback);
  if (!(v >= 0)) fail(key, "must be >= 0 (got " + fmt(v) + ")");
  return v;
}
std::int64_t Table::integer(const std::string& key) const {
  auto n = static_cast<const toml::node*>(get(key));
  if (n == nullptr) throw InputError(where(), qualified(key), "missing: expected an integer");
  if (auto i = n->as_integer()) return i->get();
  fail(key, "must be an integer, got " + type_name(*n));
}
std::int64_t Table::integer_or(const std::string& key, std::int64_t fallback) const {
  return has(key) ? integer(key) : fallback;
}
bool Table::boolean_or(const std::string& key, bool fallback) const {
  auto n = static_cast<const toml::node*>(get(key));
  if (n == nullptr) return fallback;
  if (auto b = n->as_boolean()) return b->get();
  fail(key, "must be true or false, got " + type_name(*n));
}
std::string Table::string(const std::string& key) const {
  auto n = static_cast<const toml::node*>(get(key));
  if (n == nullptr) throw InputError(where(), qualified(key), "missing: expected a string");
  if (auto s = n->as_string()) return s->get();
  fail(key, "must be a string, got " + type_name(*n));
}
std::string Table::string_or(const std::string& key, const std::string& fallback) const {
  return has(key) ? string(key) : fallback;
}
std::vector<double> Table::numbers(const std::string& key) const {
  auto n = static_cast<const toml::node*>(get(key));
  if (n == nullptr) throw InputError(where(), qualified(key), "missing: expected an array of numbers");
  auto arr = n->as_array();
  if (arr == nullptr) fail(key, "must be an array of numbers, got " + type_name(*n));
  std::vector<double> out;
  out.reserve(arr->size());
  for (const auto& e : *arr) out.push_back(node_number(*this, key, e));
  return out;
}
std::vector<std::string> Table::strings(const std::string& key) const {
  auto n = static_cast<const toml::node*>(get(key));
  if (n == nullptr) throw InputError(where(), qualified(key), "missing: expected an array of strings");
  auto arr = n->as_array();
  if (arr == nullptr) fail(key, "must be an array of strings, got " + type_name(*n));
  std::vector<std::string> out;
  for (const auto& e : *arr) {
    auto s = e.as_string();
    if (s == nullptr) fail(key, "must be an array of strings");
    out.push_back(s->get());
  }
  return out;
}
Table Table::table(const std::string& key) const {
  auto t = optional_table(key);
  if (!t) throw InputError(where(), qualified(key), "missing: expected a table [" + qualified(key) + "]");
  return *t;
}
std::optional<Table> Table::optional_table(const std::string& key) const {
  auto n = static_cast<const toml::node*>(get(key));
  if (n == nullptr) return std::nullopt;
  auto t = n->as_table();
  if (t == nullptr) fail(key, "must be a table, got " + type_name(*n));
  return Table(doc_, t, qualified(key));
}
namespace {
void leaf_paths_of(const toml::table& t, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, v] : t) {
    const std::string path = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (const auto* sub = v.as_table()) leaf_paths_of(*sub, path, out);
    else out.push_back(path);
  }
}
}  // namespace
std::vector<std::string> Table::leaf_paths() const {
  std::vector<std::string> out;
  leaf_paths_of(*as_table(node_), "", out);
  return out;
}
std::vector<Table> Table::tables(const std::string& key) const {
  auto n = static_cast<const toml::node*>(get(key));
  if (n == nullptr) throw InputError(where(), qualified(key), "missing: expected an array of tables");
  auto arr = n->as_array();
  if (arr == nullptr) fail(key, "must be an array of tables, got " + type_name(*n));
  std::vector<Table> out;
  for (std::size_t i = 0; i < arr->size(); ++i) {
    auto t = (*arr)[i].as_table();
    if (t == nullptr) fail(key, "element " + std::to_string(i) + " must be a table");
    out.push_back(Table(doc_, t, qualified(key) + "[" + std::to_string(i) + "]"));
  }
  return out;
}

Parameters Table::parameters(const std::vector<std::string>& skip) const {
  Parameters p(name_, where());
  for (const auto& [k, node] : *as_table(node_)) {
    const std::string key(k.str());
    bool skipped = false;
    for (const auto& s : skip) skipped = skipped || s == key;
    if (skipped) continue;
    get(key);
    const SourceLocation w = key_location(*doc_->impl_, doc_->file_.string(), k, &node);
    if (auto b = node.as_boolean()) p.set(key, b->get(), w);
    else if (auto i = node.as_integer()) p.set(key, i->get(), w);
    else if (auto f = node.as_floating_point()) p.set(key, f->get(), w);
    else if (auto s = node.as_string()) p.set(key, s->get(), w);
    else if (auto a = node.as_array()) {
      std::vector<double> v;
      for (const auto& e : *a) v.push_back(node_number(*this, key, e));
      p.set(key, v, w);
    } else {
      fail(key, "must be a number, string, boolean or array of numbers, got " + type_name(node));
    }
  }
  return p;
}

namespace {

bool names_table(const toml::node& n) {
  if (n.is_table()) return true;
  const auto* a = n.as_array();
  return a != nullptr && !a->empty() && a->is_array_of_tables();
}

// "[track.rail]" for a table, "soil.layers[1]" for a table of an array,
// "the top level" for the root.
std::string table_label(const std::string& name) {
  if (name.empty()) return "the top level";
  if (name.find('[') != std::string::npos) return name;
  return "[" + name + "]";
}

}  // namespace

KeySchema KeySchema::under(const std::string& prefix) const {
  KeySchema out;
  for (const auto& e : tables) out.tables.push_back({e.path.empty() ? prefix : prefix + "." + e.path, e.keys});
  return out;
}

void Table::check_keys(const KeySchema& schema) const {
  struct Found {
    const toml::table* table;
    std::string name;
  };
  struct Unknown {
    SourceLocation where;
    std::string key;
    std::string reason;
  };
  std::vector<Unknown> unknown;
  const std::string file = doc_->file_.string();
  for (const auto& entry : schema.tables) {
    // The tables at this entry's path.
    std::vector<Found> at{{as_table(node_), name_}};
    std::stringstream ss(entry.path);
    std::string part;
    while (!entry.path.empty() && std::getline(ss, part, '.')) {
      const bool each = part.size() > 2 && part.compare(part.size() - 2, 2, "[]") == 0;
      const std::string key = each ? part.substr(0, part.size() - 2) : part;
      std::vector<Found> next;
      for (const auto& f : at) {
        const toml::node* n = f.table->get(key);
        const std::string name = f.name.empty() ? key : f.name + "." + key;
        if (n == nullptr) continue;
        if (!each) {
          if (const auto* t = n->as_table()) next.push_back({t, name});
        } else if (const auto* a = n->as_array()) {
          for (std::size_t i = 0; i < a->size(); ++i)
            if (const auto* t = a->get(i)->as_table()) next.push_back({t, name + "[" + std::to_string(i) + "]"});
        }
      }
      at = std::move(next);
    }
    std::vector<keys::Candidate> valid;
    bool any_table = false;
    for (const auto& k : entry.keys) {
      if (k == "*") {
        any_table = true;
        continue;
      }
      const std::string sub = entry.path.empty() ? k : entry.path + "." + k;
      bool is_table = false;
      for (const auto& e : schema.tables) is_table = is_table || e.path == sub || e.path == sub + "[]";
      valid.push_back({k, is_table});
    }
    for (const auto& f : at) {
      for (const auto& [k, node] : *f.table) {
        const std::string key(k.str());
        const bool is_table = names_table(node);
        if (std::find(entry.keys.begin(), entry.keys.end(), key) != entry.keys.end()) continue;
        if (any_table && is_table) continue;
        unknown.push_back({key_location(*doc_->impl_, file, k, &node), f.name.empty() ? key : f.name + "." + key,
                           keys::unknown_key_reason(key, is_table, table_label(f.name), valid)});
      }
    }
  }
  if (unknown.empty()) return;
  // The first in the file (--set overrides, line 0, first of all).
  const auto first = std::min_element(unknown.begin(), unknown.end(), [](const Unknown& a, const Unknown& b) {
    return std::pair(a.where.line, a.where.column) < std::pair(b.where.line, b.where.column);
  });
  throw InputError(first->where, first->key, first->reason);
}

void Table::finish() const {
  const auto& used = doc_->impl_->used[as_table(node_)];
  for (const auto& [k, node] : *as_table(node_)) {
    const std::string key(k.str());
    if (used.count(key) == 0) {
      std::vector<keys::Candidate> valid;
      for (const auto& u : used) {
        const toml::node* n = as_table(node_)->get(u);
        valid.push_back({u, n != nullptr && names_table(*n)});
      }
      throw InputError(key_location(*doc_->impl_, doc_->file_.string(), k, &node), qualified(key),
                       keys::unknown_key_reason(key, names_table(node), table_label(name_), valid));
    }
  }
}

std::string toml_string(const std::string& text) {
  std::ostringstream quoted;
  quoted << toml::value<std::string>(text);
  return quoted.str();
}

}  // namespace railvib::study
