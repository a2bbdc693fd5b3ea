// Reading TOML configuration (vehicle, scene and scenario files) with errors that name the file,
// the line and the field. Every loader in Avalon reads through this, so every bad-input message
// has the same shape: "file:line: field: message".
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "avalon/error.h"
#include "avalon/types.h"

namespace avalon::internal {

/// A parsed document: owns the TOML tree and remembers where it came from.
class ConfigDocument {
 public:
  /// Throws ConfigError for an unreadable file or a TOML syntax error (with its line).
  static ConfigDocument FromFile(const std::filesystem::path& path);
  static ConfigDocument FromString(std::string_view text, std::string_view source_name);

  const toml::table& root() const { return *root_; }
  const std::string& source() const { return source_; }
  /// Directory that relative paths in the file are resolved against.
  const std::filesystem::path& directory() const { return directory_; }

 private:
  std::shared_ptr<toml::table> root_;
  std::string source_;
  std::filesystem::path directory_;
};

/// A view of one table that records which keys were read, so that CheckNoUnknownKeys() can reject
/// misspelt fields. Field names in errors are dotted paths ("added_mass.matrix").
class ConfigTable {
 public:
  ConfigTable(const toml::table& table, const ConfigDocument& document, std::string path);

  bool Has(std::string_view key) const;
  /// Keys in file order.
  std::vector<std::string> Keys() const;

  // Required fields: throw ConfigError if missing or of the wrong type. Numbers must be finite.
  double GetDouble(std::string_view key) const;
  std::int64_t GetInt(std::string_view key) const;
  bool GetBool(std::string_view key) const;
  std::string GetString(std::string_view key) const;
  Vector3 GetVector3(std::string_view key) const;
  std::vector<double> GetDoubleArray(std::string_view key) const;
  /// Number of elements of an array field (0 if missing or not an array).
  int CountRows(std::string_view key) const;
  /// A matrix as an array of `rows` arrays of `cols` numbers.
  Eigen::MatrixXd GetMatrix(std::string_view key, int rows, int cols) const;
  ConfigTable GetTable(std::string_view key) const;
  std::vector<ConfigTable> GetTableArray(std::string_view key) const;

  // Optional fields: the default when missing; ConfigError when present but wrong.
  double GetDouble(std::string_view key, double fallback) const;
  std::int64_t GetInt(std::string_view key, std::int64_t fallback) const;
  bool GetBool(std::string_view key, bool fallback) const;
  std::string GetString(std::string_view key, std::string_view fallback) const;
  Vector3 GetVector3(std::string_view key, const Vector3& fallback) const;
  std::optional<ConfigTable> FindTable(std::string_view key) const;
  /// An optional number that must be > 0 (or >= 0): ConfigError otherwise.
  double GetPositive(std::string_view key, double fallback) const;
  double GetNonNegative(std::string_view key, double fallback) const;

  /// Resolves a path field relative to the document's directory.
  std::filesystem::path GetPath(std::string_view key) const;

  /// Marks a key as read without reading it (handled elsewhere).
  void MarkUsed(std::string_view key) const;
  /// Throws ConfigError for the first key that nothing read.
  void CheckNoUnknownKeys() const;

  /// Throws ConfigError at this key's line.
  [[noreturn]] void Fail(std::string_view key, const std::string& message) const;
  /// Throws ConfigError at this table's line.
  [[noreturn]] void FailTable(const std::string& message) const;

  int LineOf(std::string_view key) const;
  std::string FieldName(std::string_view key) const;
  const ConfigDocument& document() const { return *document_; }
  const std::string& path() const { return path_; }

 private:
  const toml::node& Require(std::string_view key) const;
  double NumberFrom(const toml::node& node, std::string_view field) const;

  const toml::table* table_;
  const ConfigDocument* document_;
  std::string path_;
  std::shared_ptr<std::vector<std::string>> used_;
};

}  // namespace avalon::internal
