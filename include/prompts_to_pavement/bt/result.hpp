#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace p2p::bt {

/// A value or a one-line error message (ports, conversions, blackboard access).
template <typename T>
class Expected {
 public:
  Expected(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  static Expected failure(std::string message) {
    Expected result;
    result.error_ = std::move(message);
    return result;
  }

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T& operator*() const { return *value_; }
  const T* operator->() const { return &*value_; }
  /// The value, or `fallback` when this holds an error.
  T valueOr(T fallback) const { return ok() ? *value_ : std::move(fallback); }
  const std::string& error() const { return error_; }

 private:
  Expected() = default;
  std::optional<T> value_;
  std::string error_;
};

template <>
class Expected<void> {
 public:
  Expected() = default;
  static Expected failure(std::string message) {
    Expected result;
    result.failed_ = true;
    result.error_ = std::move(message);
    return result;
  }
  bool ok() const { return !failed_; }
  explicit operator bool() const { return ok(); }
  const std::string& error() const { return error_; }

 private:
  bool failed_ = false;
  std::string error_;
};

/// One finding of the loader or the validator. `line` is 1-based (0 when the problem is
/// not tied to an element); `node_path` is like "MainTree/NavigateRecovery/FollowPath";
/// `message` is one sentence that says what is wrong and what is expected instead.
struct Problem {
  int line = 0;
  std::string node_path;
  std::string message;

  /// "line 12, MainTree/Sequence/FollowPath: <message>"
  std::string toString() const;
};

/// Joins problems one per line, as `Problem::toString` writes them.
std::string toString(const std::vector<Problem>& problems);

/// A value or every problem found while producing it (loading, validating, swapping).
template <typename T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Result(std::vector<Problem> problems)          // NOLINT(google-explicit-constructor)
      : problems_(std::move(problems)) {}

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  T& value() & { return *value_; }
  const T& value() const& { return *value_; }
  T&& value() && { return std::move(*value_); }
  T* operator->() { return &*value_; }
  const std::vector<Problem>& problems() const { return problems_; }
  std::string errorText() const { return toString(problems_); }

 private:
  std::optional<T> value_;
  std::vector<Problem> problems_;
};

template <>
class Result<void> {
 public:
  Result() = default;
  Result(std::vector<Problem> problems)  // NOLINT(google-explicit-constructor)
      : problems_(std::move(problems)) {}
  bool ok() const { return problems_.empty(); }
  explicit operator bool() const { return ok(); }
  const std::vector<Problem>& problems() const { return problems_; }
  std::string errorText() const { return toString(problems_); }

 private:
  std::vector<Problem> problems_;
};

}  // namespace p2p::bt
