#pragma once

// Strict reading of YAML maps for the config loaders (scenario, vehicle, MPPI settings):
// every failure names the line and the field path, and keys nobody asked for are errors.

#include <initializer_list>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "prompts_to_pavement/world/result.hpp"

namespace p2p::world::yaml_reader {

/// Raised inside a loader and turned into "<file>:<line>: <field>: <message>" at its
/// boundary.
struct FieldError {
  int line = 0;
  std::string field;
  std::string message;
};

/// 1-based line of `node`, or `fallback` when the node carries no position.
int lineOf(const YAML::Node& node, int fallback);

/// "<field>[<index>]".
std::string indexed(const std::string& field, std::size_t index);

double toNumber(const YAML::Node& node, const std::string& field, int fallback_line);
std::vector<YAML::Node> toSequence(const YAML::Node& node, const std::string& field,
                                   int fallback_line);

/// A YAML map with a fixed set of allowed keys.
class MapReader {
 public:
  /// Fails when `node` is not a map, repeats a key, or holds a key outside `allowed_keys`.
  MapReader(const YAML::Node& node, std::string field, int fallback_line,
            std::initializer_list<const char*> allowed_keys);
  /// The same with keys known only at run time (the MPPI critics' names).
  MapReader(const YAML::Node& node, std::string field, int fallback_line,
            const std::vector<std::string>& allowed_keys);

  const std::string& field() const { return field_; }
  int line() const { return line_; }
  /// "<field>.<key>" (or just key at the top level).
  std::string fieldOf(const std::string& key) const;

  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }
  YAML::Node required(const std::string& key) const;
  /// Line of a present key's value, or of the map.
  int lineOf(const std::string& key) const;

  double number(const std::string& key) const;
  double number(const std::string& key, double default_value) const;
  double positiveNumber(const std::string& key) const;
  double positiveNumber(const std::string& key, double default_value) const;
  double nonNegativeNumber(const std::string& key, double default_value) const;
  /// A number within [low, high]; `expectation` is the message for one outside.
  double numberWithin(const std::string& key, double default_value, double low, double high,
                      const std::string& expectation) const;
  int positiveInteger(const std::string& key, int default_value) const;
  /// An integer of type T that is at least `low`; the message for another value says what
  /// is expected ("a positive integer" for low 1).
  template <typename T>
  T integer(const std::string& key, T default_value,
            T low = std::numeric_limits<T>::lowest()) const;
  /// true or false (YAML's spellings of them).
  bool boolean(const std::string& key, bool default_value) const;
  std::vector<std::string> strings(const std::string& key,
                                   const std::vector<std::string>& default_value) const;
  /// The map under `key`, read with its own allowed keys; nullopt when the key is absent.
  std::optional<MapReader> section(const std::string& key,
                                   std::initializer_list<const char*> allowed_keys) const;
  std::string string(const std::string& key) const;
  std::string string(const std::string& key, const std::string& default_value) const;

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

 private:
  YAML::Node node_;
  std::string field_;
  int line_ = 0;
};

/// "expected an integer", "expected a positive integer", ... for MapReader::integer.
std::string integerExpectation(long long low);

template <typename T>
T MapReader::integer(const std::string& key, T default_value, T low) const {
  if (!has(key)) return default_value;
  T value{};
  const YAML::Node node = node_[key];
  if (!node.IsScalar() || !YAML::convert<T>::decode(node, value) || value < low) {
    const bool any_integer = std::is_signed_v<T> && low == std::numeric_limits<T>::lowest();
    fail(key, any_integer ? "expected an integer" : integerExpectation(low));
  }
  return value;
}

/// The whole file as text; nullopt when it cannot be opened.
std::optional<std::string> readFile(const std::string& path);

/// Parses `text` and runs `read(document)`; a FieldError or a YAML syntax error becomes an
/// Error "<source>:<line>: ...".
template <typename T, typename Reader>
Result<T> readDocument(const std::string& text, const std::string& source, Reader read) {
  try {
    return read(YAML::Load(text));
  } catch (const FieldError& error) {
    return Error{source + ":" + std::to_string(error.line) + ": " + error.field + ": " +
                 error.message};
  } catch (const YAML::Exception& error) {
    return Error{source + ":" + std::to_string(error.mark.line + 1) +
                 ": invalid YAML: " + error.msg};
  }
}

}  // namespace p2p::world::yaml_reader
