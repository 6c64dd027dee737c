#include "prompts_to_pavement/world/yaml_reader.hpp"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace p2p::world::yaml_reader {

int lineOf(const YAML::Node& node, int fallback) {
  if (!node.IsDefined()) return fallback;
  const YAML::Mark mark = node.Mark();
  return mark.is_null() ? fallback : mark.line + 1;
}

std::string indexed(const std::string& field, std::size_t index) {
  return field + "[" + std::to_string(index) + "]";
}

double toNumber(const YAML::Node& node, const std::string& field, int fallback_line) {
  double value = 0.0;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
    throw FieldError{lineOf(node, fallback_line), field, "expected a number"};
  }
  return value;
}

std::vector<YAML::Node> toSequence(const YAML::Node& node, const std::string& field,
                                   int fallback_line) {
  if (!node.IsSequence()) throw FieldError{lineOf(node, fallback_line), field, "expected a list"};
  std::vector<YAML::Node> items;
  for (const YAML::Node& item : node) items.push_back(item);
  return items;
}

MapReader::MapReader(const YAML::Node& node, std::string field, int fallback_line,
                     std::initializer_list<const char*> allowed_keys)
    : MapReader(node, std::move(field), fallback_line,
                std::vector<std::string>(allowed_keys.begin(), allowed_keys.end())) {}

MapReader::MapReader(const YAML::Node& node, std::string field, int fallback_line,
                     const std::vector<std::string>& allowed_keys)
    : node_(node), field_(std::move(field)), line_(yaml_reader::lineOf(node, fallback_line)) {
  if (!node_.IsMap())
    throw FieldError{line_, field_.empty() ? "(document)" : field_, "expected a map"};
  std::set<std::string> seen;
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (!seen.insert(key).second) {
      throw FieldError{yaml_reader::lineOf(entry.first, line_), fieldOf(key),
                       "duplicate key (expected each key once)"};
    }
    bool known = false;
    std::string expected;
    for (const std::string& allowed : allowed_keys) {
      known = known || key == allowed;
      expected += (expected.empty() ? "" : ", ") + allowed;
    }
    if (!known) {
      throw FieldError{yaml_reader::lineOf(entry.first, line_), fieldOf(key),
                       "unknown key (expected one of: " + expected + ")"};
    }
  }
}

std::string MapReader::fieldOf(const std::string& key) const {
  return field_.empty() ? key : field_ + "." + key;
}

YAML::Node MapReader::required(const std::string& key) const {
  const YAML::Node value = node_[key];
  if (!value) throw FieldError{line_, fieldOf(key), "required key is missing"};
  return value;
}

int MapReader::lineOf(const std::string& key) const {
  return yaml_reader::lineOf(node_[key], line_);
}

double MapReader::number(const std::string& key) const {
  return toNumber(required(key), fieldOf(key), line_);
}

double MapReader::number(const std::string& key, double default_value) const {
  return has(key) ? number(key) : default_value;
}

double MapReader::positiveNumber(const std::string& key) const {
  const double value = number(key);
  if (value <= 0.0) fail(key, "expected a positive number");
  return value;
}

double MapReader::positiveNumber(const std::string& key, double default_value) const {
  return has(key) ? positiveNumber(key) : default_value;
}

double MapReader::nonNegativeNumber(const std::string& key, double default_value) const {
  const double value = number(key, default_value);
  if (value < 0.0) fail(key, "expected a non-negative number");
  return value;
}

double MapReader::numberWithin(const std::string& key, double default_value, double low,
                               double high, const std::string& expectation) const {
  const double value = number(key, default_value);
  if (value < low || value > high) fail(key, expectation);
  return value;
}

int MapReader::positiveInteger(const std::string& key, int default_value) const {
  return integer<int>(key, default_value, 1);
}

std::string integerExpectation(long long low) {
  if (low == 0) return "expected a non-negative integer";
  if (low == 1) return "expected a positive integer";
  return "expected an integer >= " + std::to_string(low);
}

bool MapReader::boolean(const std::string& key, bool default_value) const {
  if (!has(key)) return default_value;
  bool value = false;
  const YAML::Node node = node_[key];
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    fail(key, "expected true or false");
  }
  return value;
}

std::vector<std::string> MapReader::strings(const std::string& key,
                                            const std::vector<std::string>& default_value) const {
  if (!has(key)) return default_value;
  std::vector<std::string> values;
  for (const YAML::Node& item : toSequence(node_[key], fieldOf(key), line_)) {
    if (!item.IsScalar()) {
      throw FieldError{yaml_reader::lineOf(item, lineOf(key)), fieldOf(key),
                       "expected a list of strings"};
    }
    values.push_back(item.Scalar());
  }
  return values;
}

std::optional<MapReader> MapReader::section(const std::string& key,
                                            std::initializer_list<const char*> allowed_keys) const {
  if (!has(key)) return std::nullopt;
  return MapReader(node_[key], fieldOf(key), lineOf(key), allowed_keys);
}

std::string MapReader::string(const std::string& key) const {
  const YAML::Node value = required(key);
  if (!value.IsScalar()) fail(key, "expected a string");
  return value.Scalar();
}

std::string MapReader::string(const std::string& key, const std::string& default_value) const {
  return has(key) ? string(key) : default_value;
}

void MapReader::fail(const std::string& key, const std::string& message) const {
  throw FieldError{lineOf(key), fieldOf(key), message};
}

std::optional<std::string> readFile(const std::string& path) {
  std::ifstream file(path);
  if (!file) return std::nullopt;
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

}  // namespace p2p::world::yaml_reader
