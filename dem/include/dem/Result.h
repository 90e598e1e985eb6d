#pragma once

#include <optional>
#include <string>
#include <utility>

namespace plowshare::dem {

// Value-or-error return for set-up code (GCC 12 has no std::expected in C++20).
template <typename T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
  static Result failure(std::string message) { return Result(std::move(message), 0); }

  bool ok() const { return value_.has_value(); }
  explicit operator bool() const { return ok(); }
  const std::string& error() const { return error_; }
  T& value() & { return *value_; }
  const T& value() const& { return *value_; }
  T&& value() && { return std::move(*value_); }
  T* operator->() { return &*value_; }
  const T* operator->() const { return &*value_; }

 private:
  Result(std::string message, int) : error_(std::move(message)) {}
  std::optional<T> value_;
  std::string error_;
};

// Error list for validate(): empty means valid.
using ErrorText = std::optional<std::string>;

}  // namespace plowshare::dem
