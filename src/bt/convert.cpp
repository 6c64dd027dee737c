#include "prompts_to_pavement/bt/convert.hpp"

#include <cxxabi.h>

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <memory>

namespace p2p::bt {
namespace detail {
namespace {

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

std::string quoted(std::string_view text) {
  return "'" + std::string(text) + "'";
}

}  // namespace

Expected<std::int64_t> parseInteger(std::string_view text) {
  const std::string_view trimmed = trim(text);
  std::string_view digits = trimmed;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size()) {
    return Expected<std::int64_t>::failure(quoted(text) + " is not an integer");
  }
  return value;
}

Expected<std::uint64_t> parseUnsigned(std::string_view text) {
  const std::string_view digits = trim(text);
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size()) {
    return Expected<std::uint64_t>::failure(quoted(text) + " is not a non-negative integer");
  }
  return value;
}

Expected<double> parseDouble(std::string_view text) {
  std::string_view digits = trim(text);
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() ||
      !std::isfinite(value)) {
    return Expected<double>::failure(quoted(text) + " is not a number");
  }
  return value;
}

Expected<bool> parseBool(std::string_view text) {
  const std::string_view word = trim(text);
  if (word == "true" || word == "True" || word == "TRUE" || word == "1") return true;
  if (word == "false" || word == "False" || word == "FALSE" || word == "0") return false;
  return Expected<bool>::failure(quoted(text) + " is not a boolean (write true or false)");
}

std::string formatDouble(double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (error != std::errc()) return std::to_string(value);
  return std::string(buffer, end);
}

std::string demangle(const char* mangled_name) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> readable(
      abi::__cxa_demangle(mangled_name, nullptr, nullptr, &status), std::free);
  return status == 0 && readable ? std::string(readable.get()) : std::string(mangled_name);
}

}  // namespace detail

Expected<geometry::Pose2D> StringConverter<geometry::Pose2D>::fromString(std::string_view text) {
  double parts[3] = {0.0, 0.0, 0.0};
  std::string_view rest = text;
  for (int index = 0; index < 3; ++index) {
    const std::size_t separator = rest.find(';');
    const bool last = index == 2;
    if (last != (separator == std::string_view::npos)) {
      return Expected<geometry::Pose2D>::failure(
          "'" + std::string(text) + "' is not a pose; write three numbers as \"x;y;yaw\"");
    }
    auto number = detail::parseDouble(rest.substr(0, separator));
    if (!number) {
      return Expected<geometry::Pose2D>::failure(
          "'" + std::string(text) + "' is not a pose; write three numbers as \"x;y;yaw\"");
    }
    parts[index] = *number;
    if (!last) rest.remove_prefix(separator + 1);
  }
  return geometry::Pose2D{parts[0], parts[1], parts[2]};
}

std::string StringConverter<geometry::Pose2D>::toString(const geometry::Pose2D& pose) {
  return detail::formatDouble(pose.x) + ";" + detail::formatDouble(pose.y) + ";" +
         detail::formatDouble(pose.yaw);
}

}  // namespace p2p::bt
