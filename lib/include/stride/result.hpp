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
  io,                // a file or stream could not be opened, read or written (field: the path, if any)
};

// Build errors with the named constructors, which say what kind of failure it is and put the field first:
//   return Error::invalid_argument("body.thigh", "body thigh must be a finite number");
//   return Error::infeasible("swing foot hits the terrain").at_x(hit_x).at_step(i);
struct Error {
  ErrorKind kind = ErrorKind::invalid_argument;
  std::string message;      // what is wrong, in words a user can act on
  std::string field;        // which field or feature ("terrain feature 3 (stairs): rise"), empty if none
  double x = std::nan("");  // where along the walk, engine frame, m; NaN when it has no place
  int step = -1;            // which step of the walk (0-based), -1 when not about one step

  static Error invalid_argument(std::string field, std::string message) {
    return make(ErrorKind::invalid_argument, std::move(field), std::move(message));
  }
  static Error io(std::string path, std::string message) {
    return make(ErrorKind::io, std::move(path), std::move(message));
  }
  static Error unreachable(std::string message) {
    return make(ErrorKind::unreachable, {}, std::move(message));
  }
  static Error infeasible(std::string message) { return make(ErrorKind::infeasible, {}, std::move(message)); }
  static Error no_plan(std::string message) { return make(ErrorKind::no_plan, {}, std::move(message)); }

  // The same error placed along the walk (engine frame, m) or at a step of it (0-based).
  Error at_x(double where) && {
    x = where;
    return std::move(*this);
  }
  Error at_step(int index) && {
    step = index;
    return std::move(*this);
  }
  Error in_field(std::string name) && {
    field = std::move(name);
    return std::move(*this);
  }

 private:
  static Error make(ErrorKind kind, std::string field, std::string message) {
    Error e;
    e.kind = kind;
    e.message = std::move(message);
    e.field = std::move(field);
    return e;
  }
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
