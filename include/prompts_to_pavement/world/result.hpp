#pragma once

#include <string>

#include "prompts_to_pavement/result.hpp"

namespace p2p::world {

/// An error as a value: one actionable message (what, where, what was expected).
struct Error {
  std::string message;
};

/// A value or an Error; `error()` gives the message.
template <typename T>
class Result : public p2p::Result<T, Error> {
 public:
  using p2p::Result<T, Error>::Result;
  const std::string& error() const { return p2p::Result<T, Error>::error().message; }
};

}  // namespace p2p::world
