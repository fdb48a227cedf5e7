#pragma once
/// \file expected.hpp
/// Error values returned across the library boundary (the library never throws across its API).

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace landsite {

/// Why a call could not run. Distinct from `Status`, which says how a solve ended.
enum class ErrorCode : unsigned char {
  kIo,       ///< a file could not be opened, read or written
  kParse,    ///< the text is not well-formed (JSON, CSV, a number)
  kInvalid,  ///< well-formed but violates the contract (non-convex polygon, min >= max, ...)
  kUsage,    ///< the caller asked for something that makes no sense (bad option value)
};

/// An input error: `item` names the offending element (`hazards[3]`, `region.min`), `detail`
/// says why, in words meant for a person.
struct Error {
  ErrorCode code = ErrorCode::kInvalid;
  std::string item;
  std::string detail;

  /// "item: detail", or just the detail when there is no item.
  [[nodiscard]] std::string message() const { return item.empty() ? detail : item + ": " + detail; }
};

/// Wraps an `Error` so that `Expected<T>` can be constructed from it unambiguously.
struct Unexpected {
  Error error;
};

[[nodiscard]] inline Unexpected make_error(ErrorCode code, std::string item, std::string detail) {
  return Unexpected{Error{code, std::move(item), std::move(detail)}};
}

/// Either a value or an `Error`; a minimal stand-in for C++23 `std::expected`. Discarding one
/// is a warning: an error must be looked at.
template <class T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : state_(std::move(value)) {}         // NOLINT(google-explicit-constructor)
  Expected(Unexpected e) : state_(std::move(e.error)) {}  // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool has_value() const noexcept { return state_.index() == 0; }
  explicit operator bool() const noexcept { return has_value(); }

  /// Preconditions: has_value().
  T& value() & { return std::get<0>(state_); }
  const T& value() const& { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  /// Preconditions: !has_value().
  [[nodiscard]] const Error& error() const { return std::get<1>(state_); }

 private:
  std::variant<T, Error> state_;
};

/// Success, or an `Error`: what a call that returns nothing else returns.
template <>
class [[nodiscard]] Expected<void> {
 public:
  Expected() = default;
  Expected(Unexpected e) : error_(std::move(e.error)) {}  // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool has_value() const noexcept { return !error_.has_value(); }
  explicit operator bool() const noexcept { return has_value(); }

  /// Preconditions: !has_value().
  [[nodiscard]] const Error& error() const { return *error_; }

 private:
  std::optional<Error> error_;
};

}  // namespace landsite
