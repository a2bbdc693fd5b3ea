#include "internal/config_reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "internal/bullet_range.h"

namespace avalon::internal {
namespace {

const char* TypeName(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
    case toml::node_type::time:
    case toml::node_type::date_time:
      return "a date/time";
    default:
      return "nothing";
  }
}

int LineOfNode(const toml::node& node) { return int(node.source().begin.line); }

}  // namespace

ConfigDocument ConfigDocument::FromFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path.string(), 0, "", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  ConfigDocument doc = FromString(text.str(), path.string());
  doc.directory_ = path.parent_path();
  return doc;
}

ConfigDocument ConfigDocument::FromString(std::string_view text, std::string_view source_name) {
  ConfigDocument doc;
  doc.source_ = std::string(source_name);
  try {
    doc.root_ = std::make_shared<toml::table>(toml::parse(text, std::string(source_name)));
  } catch (const toml::parse_error& e) {
    throw ConfigError(doc.source_, int(e.source().begin.line), "",
                      "TOML syntax error: " + std::string(e.description()));
  }
  return doc;
}

ConfigTable::ConfigTable(const toml::table& table, const ConfigDocument& document, std::string path)
    : table_(&table),
      document_(&document),
      path_(std::move(path)),
      used_(std::make_shared<std::vector<std::string>>()) {}

bool ConfigTable::Has(std::string_view key) const { return table_->contains(key); }

std::vector<std::string> ConfigTable::Keys() const {
  std::vector<std::pair<int, std::string>> keyed;
  for (const auto& [key, node] : *table_)
    keyed.emplace_back(LineOfNode(node), std::string(key.str()));
  std::stable_sort(keyed.begin(), keyed.end());
  std::vector<std::string> keys;
  for (auto& [line, key] : keyed) keys.push_back(std::move(key));
  return keys;
}

std::string ConfigTable::FieldName(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

int ConfigTable::LineOf(std::string_view key) const {
  const toml::node* node = table_->get(key);
  return node ? LineOfNode(*node) : int(table_->source().begin.line);
}

void ConfigTable::Fail(std::string_view key, const std::string& message) const {
  throw ConfigError(document_->source(), LineOf(key), FieldName(key), message);
}

void ConfigTable::FailTable(const std::string& message) const {
  throw ConfigError(document_->source(), int(table_->source().begin.line), path_, message);
}

void ConfigTable::MarkUsed(std::string_view key) const { used_->emplace_back(key); }

void ConfigTable::CheckNoUnknownKeys() const {
  for (const std::string& key : Keys()) {
    if (std::find(used_->begin(), used_->end(), key) == used_->end()) {
      Fail(key, "unknown field (misspelt, or not valid here)");
    }
  }
}

const toml::node& ConfigTable::Require(std::string_view key) const {
  MarkUsed(key);
  const toml::node* node = table_->get(key);
  if (node == nullptr) {
    // A missing section has no line; a missing field is reported at its table's header.
    const int line = path_.empty() ? 0 : int(table_->source().begin.line);
    throw ConfigError(document_->source(), line, FieldName(key), "missing required field");
  }
  return *node;
}

double ConfigTable::NumberFrom(const toml::node& node, std::string_view field) const {
  double value = 0;
  if (const auto* i = node.as_integer()) {
    value = double(i->get());
  } else if (const auto* f = node.as_floating_point()) {
    value = f->get();
  } else {
    throw ConfigError(document_->source(), LineOfNode(node), std::string(field),
                      std::string("expected a number, found ") + TypeName(node));
  }
  if (!std::isfinite(value)) {
    throw ConfigError(document_->source(), LineOfNode(node), std::string(field),
                      "must be a finite number (not nan or inf)");
  }
  // Every number of a file reaches Bullet one way or another: one it would hold as infinity is
  // named here, not later as a symptom ("the body must be dynamic").
  const MagnitudeRange range = BulletScalarRange();
  if (!range.Contains(std::abs(value))) {
    throw ConfigError(document_->source(), LineOfNode(node), std::string(field),
                      OutsideBulletRange(value, {-range.max, range.max}, "any number"));
  }
  return value;
}

double ConfigTable::GetDouble(std::string_view key) const {
  return NumberFrom(Require(key), FieldName(key));
}

std::int64_t ConfigTable::GetInt(std::string_view key) const {
  const toml::node& node = Require(key);
  if (const auto* i = node.as_integer()) return i->get();
  Fail(key, std::string("expected an integer, found ") + TypeName(node));
}

bool ConfigTable::GetBool(std::string_view key) const {
  const toml::node& node = Require(key);
  if (const auto* b = node.as_boolean()) return b->get();
  Fail(key, std::string("expected true or false, found ") + TypeName(node));
}

std::string ConfigTable::GetString(std::string_view key) const {
  const toml::node& node = Require(key);
  if (const auto* s = node.as_string()) return s->get();
  Fail(key, std::string("expected a string, found ") + TypeName(node));
}

std::vector<double> ConfigTable::GetDoubleArray(std::string_view key) const {
  const toml::node& node = Require(key);
  const toml::array* array = node.as_array();
  if (array == nullptr)
    Fail(key, std::string("expected an array of numbers, found ") + TypeName(node));
  std::vector<double> values;
  for (size_t i = 0; i < array->size(); ++i) {
    values.push_back(NumberFrom(*array->get(i), FieldName(key) + "[" + std::to_string(i) + "]"));
  }
  return values;
}

Vector3 ConfigTable::GetVector3(std::string_view key) const {
  const std::vector<double> v = GetDoubleArray(key);
  if (v.size() != 3) Fail(key, "expected 3 numbers [x, y, z], found " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

int ConfigTable::CountRows(std::string_view key) const {
  const toml::node* node = table_->get(key);
  const toml::array* array = node ? node->as_array() : nullptr;
  return array ? int(array->size()) : 0;
}

Eigen::MatrixXd ConfigTable::GetMatrix(std::string_view key, int rows, int cols) const {
  const toml::node& node = Require(key);
  const toml::array* array = node.as_array();
  const std::string shape = std::to_string(rows) + " rows of " + std::to_string(cols) + " numbers";
  if (array == nullptr || int(array->size()) != rows) Fail(key, "expected " + shape);
  Eigen::MatrixXd m(rows, cols);
  for (int r = 0; r < rows; ++r) {
    const toml::array* row = array->get(size_t(r))->as_array();
    if (row == nullptr || int(row->size()) != cols) {
      throw ConfigError(document_->source(), LineOfNode(*array->get(size_t(r))),
                        FieldName(key) + "[" + std::to_string(r) + "]", "expected " + shape);
    }
    for (int c = 0; c < cols; ++c) {
      m(r, c) = NumberFrom(*row->get(size_t(c)), FieldName(key) + "[" + std::to_string(r) + "][" +
                                                     std::to_string(c) + "]");
    }
  }
  return m;
}

ConfigTable ConfigTable::GetTable(std::string_view key) const {
  const toml::node& node = Require(key);
  const toml::table* table = node.as_table();
  if (table == nullptr) Fail(key, std::string("expected a table, found ") + TypeName(node));
  return ConfigTable(*table, *document_, FieldName(key));
}

std::vector<ConfigTable> ConfigTable::GetTableArray(std::string_view key) const {
  const toml::node& node = Require(key);
  const toml::array* array = node.as_array();
  if (array == nullptr)
    Fail(key, std::string("expected an array of tables, found ") + TypeName(node));
  std::vector<ConfigTable> tables;
  for (size_t i = 0; i < array->size(); ++i) {
    const toml::table* table = array->get(i)->as_table();
    const std::string field = FieldName(key) + "[" + std::to_string(i) + "]";
    if (table == nullptr) {
      throw ConfigError(document_->source(), LineOfNode(*array->get(i)), field, "expected a table");
    }
    tables.emplace_back(*table, *document_, field);
  }
  return tables;
}

double ConfigTable::GetDouble(std::string_view key, double fallback) const {
  return Has(key) ? GetDouble(key) : (MarkUsed(key), fallback);
}
std::int64_t ConfigTable::GetInt(std::string_view key, std::int64_t fallback) const {
  return Has(key) ? GetInt(key) : (MarkUsed(key), fallback);
}
bool ConfigTable::GetBool(std::string_view key, bool fallback) const {
  return Has(key) ? GetBool(key) : (MarkUsed(key), fallback);
}
std::string ConfigTable::GetString(std::string_view key, std::string_view fallback) const {
  return Has(key) ? GetString(key) : (MarkUsed(key), std::string(fallback));
}
Vector3 ConfigTable::GetVector3(std::string_view key, const Vector3& fallback) const {
  return Has(key) ? GetVector3(key) : (MarkUsed(key), fallback);
}
std::optional<ConfigTable> ConfigTable::FindTable(std::string_view key) const {
  if (!Has(key)) {
    MarkUsed(key);
    return std::nullopt;
  }
  return GetTable(key);
}

double ConfigTable::GetPositive(std::string_view key, double fallback) const {
  const double v = GetDouble(key, fallback);
  if (!(v > 0)) Fail(key, "must be > 0");
  return v;
}

double ConfigTable::GetNonNegative(std::string_view key, double fallback) const {
  const double v = GetDouble(key, fallback);
  if (!(v >= 0)) Fail(key, "must be >= 0");
  return v;
}

std::filesystem::path ConfigTable::GetPath(std::string_view key) const {
  const std::filesystem::path p = GetString(key);
  return p.is_absolute() ? p : document_->directory() / p;
}

}  // namespace avalon::internal
