#pragma once

#include <string>
#include <utility>
#include <variant>

namespace p2p::world {

/// An error as a value: one actionable message (what, where, what was expected).
struct Error {
  std::string message;
};

/// Either a value or an Error. Accessing the wrong alternative is a programming error
/// (std::bad_variant_access).
template <typename T>
class Result {
 public:
  Result(T value) : data_(std::move(value)) {}
  Result(Error error) : data_(std::move(error)) {}

  bool ok() const { return std::holds_alternative<T>(data_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& { return std::get<T>(data_); }
  T& value() & { return std::get<T>(data_); }
  T&& value() && { return std::get<T>(std::move(data_)); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const std::string& error() const { return std::get<Error>(data_).message; }

 private:
  std::variant<T, Error> data_;
};

}  // namespace p2p::world
