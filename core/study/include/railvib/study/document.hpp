// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Study-file reading (TOML, format 1; DESIGN §5).
//
// A Document is a parsed study file plus command-line overrides
// (`--set key=value`). Sections are read through Table: typed, checked reads
// that mark each key as used, so that `finish()` can report every key no
// reader asked for as an error at its own file:line:column. toml++ stays an
// implementation detail.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <railvib/core/error.hpp>
#include <railvib/core/parameters.hpp>

namespace railvib::study {

class Document;

/// The keys a study table and its sub-tables may hold, checked before any
/// value is read (Table::check_keys) so that a typo is reported as the
/// unknown key it is, with the nearest valid key, before any "missing" error.
/// Each entry lists the keys of one table below the checked one: path "" is
/// the table itself, "rail" its sub-table [..rail], "layers[]" every table of
/// the array of tables `layers`. A key "*" admits any sub-table (one that a
/// plugin checks, e.g. [simulation.newmark]). A key that names a sub-table
/// must also be listed in its parent's keys.
struct KeySchema {
  struct Entry {
    std::string path;
    std::vector<std::string> keys;
  };
  std::vector<Entry> tables;

  /// This schema with every path below `prefix` ("vehicle" + "composition"
  /// → "vehicle.composition"), for composing a section's schema into the
  /// document's.
  [[nodiscard]] KeySchema under(const std::string& prefix) const;
};

class Table {
 public:
  [[nodiscard]] bool has(const std::string& key) const;
  /// Dotted name of this table in the file ("track.rail"; "" for the root).
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] std::string qualified(const std::string& key) const { return name_.empty() ? key : name_ + "." + key; }
  [[nodiscard]] SourceLocation where(const std::string& key) const;
  [[nodiscard]] SourceLocation where() const;
  /// Location of a key below this table given as a path ("rail.E",
  /// "layers[1].E"); where the path stops existing, the last table reached.
  /// Reads nothing (marks no key used).
  [[nodiscard]] SourceLocation locate(const std::string& path) const;
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

  [[nodiscard]] double number(const std::string& key) const;
  [[nodiscard]] double number_or(const std::string& key, double fallback) const;
  [[nodiscard]] std::optional<double> optional_number(const std::string& key) const;
  /// Number with a check: `> 0` when positive, `>= 0` otherwise.
  [[nodiscard]] double positive(const std::string& key) const;
  [[nodiscard]] double positive_or(const std::string& key, double fallback) const;
  [[nodiscard]] double non_negative_or(const std::string& key, double fallback) const;
  [[nodiscard]] std::int64_t integer(const std::string& key) const;
  [[nodiscard]] std::int64_t integer_or(const std::string& key, std::int64_t fallback) const;
  [[nodiscard]] bool boolean_or(const std::string& key, bool fallback) const;
  [[nodiscard]] std::string string(const std::string& key) const;
  [[nodiscard]] std::string string_or(const std::string& key, const std::string& fallback) const;
  [[nodiscard]] std::vector<double> numbers(const std::string& key) const;
  [[nodiscard]] std::vector<std::string> strings(const std::string& key) const;
  [[nodiscard]] Table table(const std::string& key) const;
  [[nodiscard]] std::optional<Table> optional_table(const std::string& key) const;
  /// An array of tables (`[[x]]` or `x = [{…}, {…}]`).
  [[nodiscard]] std::vector<Table> tables(const std::string& key) const;
  /// Dotted paths of the values below this table that are not tables
  /// ("speed_kmh", "track.sleepers"), sub-tables expanded, in key order.
  /// Reads nothing (marks no key used).
  [[nodiscard]] std::vector<std::string> leaf_paths() const;

  /// The flat scalar/array-of-number keys of this table as Parameters for a
  /// plugin, except `skip`. Marks them used here: the plugin host checks them.
  [[nodiscard]] Parameters parameters(const std::vector<std::string>& skip = {}) const;

  /// Throws InputError for the key, among those `schema` does not admit in
  /// this table and its sub-tables, that comes first in the file; the reason
  /// names the nearest valid key (core/keys.hpp). Reads nothing.
  void check_keys(const KeySchema& schema) const;

  /// Throws InputError for the first key of this table that nobody read
  /// (naming the nearest key that was read).
  void finish() const;

 private:
  friend class Document;
  Table(std::shared_ptr<const Document> doc, const void* node, std::string name)
      : doc_(std::move(doc)), node_(node), name_(std::move(name)) {}
  const void* get(const std::string& key) const;  // marks used
  std::shared_ptr<const Document> doc_;
  const void* node_;  // const toml::table*
  std::string name_;
};

class Document : public std::enable_shared_from_this<Document> {
 public:
  /// Parses `file` and applies `overrides` ("dotted.key=value", the value in
  /// TOML syntax, or a bare string). Throws InputError on syntax errors.
  static std::shared_ptr<Document> load(const std::filesystem::path& file,
                                        const std::vector<std::string>& overrides = {});
  /// Parses TOML text (for tests and tools); `name` stands for the file name.
  static std::shared_ptr<Document> parse(const std::string& text, const std::string& name,
                                         const std::vector<std::string>& overrides = {});

  [[nodiscard]] Table root() const;
  /// The document as TOML text, overrides applied: the same study when
  /// parsed again (comments and the order of keys are not kept).
  [[nodiscard]] std::string to_toml() const;
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }
  /// Resolves a path written in the study relative to the study's folder.
  [[nodiscard]] std::filesystem::path resolve(const std::filesystem::path& p) const;

  ~Document();
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  struct Impl;

 private:
  Document();
  friend class Table;
  std::filesystem::path file_;
  std::unique_ptr<Impl> impl_;
};

/// `text` as a TOML string (quoted, escaped), as --set reads a value.
[[nodiscard]] std::string toml_string(const std::string& text);

}  // namespace railvib::study
