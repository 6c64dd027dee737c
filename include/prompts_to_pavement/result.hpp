#pragma once

#include <utility>
#include <variant>

namespace p2p {

/// Either a value or an error: errors are values at module boundaries. Accessing the wrong
/// alternative is a programming error (std::bad_variant_access). Modules alias it with
/// their own error type (world::Result, agents::Result).
template <typename T, typename E>
class Result {
 public:
  Result(T value) : data_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Result(E error) : data_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  bool ok() const { return std::holds_alternative<T>(data_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& { return std::get<T>(data_); }
  T& value() & { return std::get<T>(data_); }
  T&& value() && { return std::get<T>(std::move(data_)); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const E& error() const { return std::get<E>(data_); }

 private:
  std::variant<T, E> data_;
};

}  // namespace p2p
