#pragma once
// Expected failures are values: Result<T> holds a T or an Error whose message names the problem and the
// place (field, index, file and line where the caller knows them).

#include <string>
#include <utility>
#include <variant>

#include "omnitopo/core/contract.h"

namespace omnitopo {

/// An expected failure a user can act on: what was wrong, and where.
struct Error {
  std::string message;  ///< what was wrong, for a person ("sector_deg = 7 does not divide 360")
  std::string where;    ///< the field, id or file:line it concerns; may be empty

  /// "where: message", or the message alone.
  std::string describe() const { return where.empty() ? message : where + ": " + message; }
};

/// A value or an Error; test it before use.
template <class T>
class [[nodiscard]] Result {
 public:
  /// Holds a value; implicit so that a function returning Result<T> can `return value;`.
  Result(T value) : v_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  /// Holds an error; implicit so that a function can `return Error{...};`.
  Result(Error error) : v_(std::move(error)) {}  // NOLINT(google-explicit-constructor)
  /// True when a value is held.
  bool ok() const noexcept { return v_.index() == 0; }
  /// Same as ok().
  explicit operator bool() const noexcept { return ok(); }
  /// The value; precondition: ok() (RESULT-1).
  const T& value() const& {
    OMNITOPO_EXPECTS("RESULT-1", ok());
    return std::get<0>(v_);
  }
  /// The value, modifiable; precondition: ok() (RESULT-1).
  T& value() & {
    OMNITOPO_EXPECTS("RESULT-1", ok());
    return std::get<0>(v_);
  }
  /// The value moved out of an rvalue Result (`std::move(r).value()`); precondition: ok() (RESULT-1).
  T&& value() && {
    OMNITOPO_EXPECTS("RESULT-1", ok());
    return std::get<0>(std::move(v_));
  }
  /// The error; precondition: !ok() (RESULT-1).
  const Error& error() const {
    OMNITOPO_EXPECTS("RESULT-1", !ok());
    return std::get<1>(v_);
  }

 private:
  std::variant<T, Error> v_;
};

/// Result of an operation that returns nothing but may fail.
struct Ok {};
/// Success (ok(), holding Ok{}) or an Error: what validate() and other value-less operations return.
using Status = Result<Ok>;

}  // namespace omnitopo
