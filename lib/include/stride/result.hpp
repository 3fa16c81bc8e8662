#pragma once
// Errors are values in the engine: every fallible function returns Result<T>, which holds either the value or
// an Error saying what failed and where. Exceptions never cross the library boundary.

#include <cmath>
#include <string>
#include <utility>
#include <variant>

namespace stride {

enum class ErrorKind {
  invalid_argument,  // the caller's data breaks a documented rule (a field, a feature, a body dimension)
  unreachable,       // a leg cannot reach the target (IK)
  infeasible,        // a step cannot be synthesised (joint limits, swing curve, support)
  no_plan,           // the planner found no way on, or exhausted its budget
};

struct Error {
  ErrorKind kind = ErrorKind::invalid_argument;
  std::string message;      // what is wrong, in words a user can act on
  std::string field;        // which field or feature ("terrain feature 3 (stairs): rise"), empty if none
  double x = std::nan("");  // where along the walk, engine frame, m; NaN when it has no place
  int step = -1;            // which step of the walk (0-based), -1 when not about one step
};

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : data_(std::move(value)) {}      // NOLINT: implicit on purpose, like std::expected
  Result(Error error) : data_(std::move(error)) {}  // NOLINT

  bool ok() const { return std::holds_alternative<T>(data_); }
  explicit operator bool() const { return ok(); }
  const T& value() const& { return std::get<T>(data_); }
  T& value() & { return std::get<T>(data_); }
  T&& value() && { return std::get<T>(std::move(data_)); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }
  const Error& error() const { return std::get<Error>(data_); }

 private:
  std::variant<T, Error> data_;
};

// For functions that return nothing but may fail.
struct Ok {};
using Status = Result<Ok>;

}  // namespace stride
