#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "prompts_to_pavement/bt/convert.hpp"

namespace p2p::bt {

enum class PortDirection { INPUT, OUTPUT, INOUT };

std::string_view toString(PortDirection direction);

/// Inclusive bounds of a numeric port, checked by the validator on literals and by
/// `getInput` on blackboard values.
struct NumericRange {
  double min = 0.0;
  double max = 0.0;
  bool contains(double value) const { return value >= min && value <= max; }
};

/// The declaration of one port of a node model.
class PortInfo {
 public:
  PortInfo(std::string name, PortDirection direction, const TypeInfo& type, std::string description)
      : name_(std::move(name)),
        direction_(direction),
        type_(&type),
        description_(std::move(description)) {}

  /// Restricts the numeric values this port accepts to [min, max].
  PortInfo& range(double min, double max) & {
    range_ = NumericRange{min, max};
    return *this;
  }
  PortInfo&& range(double min, double max) && {
    range_ = NumericRange{min, max};
    return std::move(*this);
  }
  PortInfo& setDefault(std::string default_text) {
    default_ = std::move(default_text);
    return *this;
  }

  const std::string& name() const { return name_; }
  PortDirection direction() const { return direction_; }
  const TypeInfo& type() const { return *type_; }
  const std::string& description() const { return description_; }
  /// The default as XML text (a literal, or a "{key}" blackboard reference).
  const std::optional<std::string>& defaultValue() const { return default_; }
  const std::optional<NumericRange>& numericRange() const { return range_; }
  /// An input (or inout) port without a default must be written in the XML.
  bool isRequired() const { return direction_ != PortDirection::OUTPUT && !default_; }

 private:
  std::string name_;
  PortDirection direction_;
  const TypeInfo* type_;
  std::string description_;
  std::optional<std::string> default_;
  std::optional<NumericRange> range_;
};

/// The ports of a node model, in declaration order.
using PortsList = std::vector<PortInfo>;

namespace detail {
template <typename T, typename DefaultT>
std::string defaultToText(const DefaultT& value) {
  if constexpr (std::is_convertible_v<DefaultT, std::string_view>) {
    return std::string(std::string_view(value));
  } else {
    return convertToString<T>(static_cast<T>(value));
  }
}
}  // namespace detail

/// A required input port (no default).
template <typename T>
PortInfo InputPort(std::string name, std::string description = {}) {
  return PortInfo(std::move(name), PortDirection::INPUT, typeInfo<T>(), std::move(description));
}

/// An optional input port; `default_value` is a T or its XML text (also "{key}").
template <typename T, typename DefaultT>
PortInfo InputPort(std::string name, const DefaultT& default_value, std::string description) {
  PortInfo port(std::move(name), PortDirection::INPUT, typeInfo<T>(), std::move(description));
  port.setDefault(detail::defaultToText<T>(default_value));
  return port;
}

template <typename T>
PortInfo OutputPort(std::string name, std::string description = {}) {
  return PortInfo(std::move(name), PortDirection::OUTPUT, typeInfo<T>(), std::move(description));
}

/// An output port written to `default_key` ("{key}") unless the XML remaps it.
template <typename T>
PortInfo OutputPort(std::string name, std::string default_key, std::string description) {
  PortInfo port(std::move(name), PortDirection::OUTPUT, typeInfo<T>(), std::move(description));
  port.setDefault(std::move(default_key));
  return port;
}

template <typename T>
PortInfo BidirectionalPort(std::string name, std::string description = {}) {
  return PortInfo(std::move(name), PortDirection::INOUT, typeInfo<T>(), std::move(description));
}

template <typename T, typename DefaultT>
PortInfo BidirectionalPort(std::string name, const DefaultT& default_value,
                           std::string description) {
  PortInfo port(std::move(name), PortDirection::INOUT, typeInfo<T>(), std::move(description));
  port.setDefault(detail::defaultToText<T>(default_value));
  return port;
}

/// True for "{key}"; sets `key` to what lies between the braces ("=" means: the port name).
bool isBlackboardReference(std::string_view text, std::string_view* key = nullptr);

}  // namespace p2p::bt
