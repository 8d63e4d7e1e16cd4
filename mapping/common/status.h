#pragma once
// Status and StatusOr: how per-scan code in mapping/ reports failure without throwing.

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace richmap {

// The outcome of an operation: ok, or an error with a message naming what was wrong and where.
class Status {
 public:
  Status() = default;
  static Status Ok() { return Status(); }
  static Status Error(std::string message) { return Status(std::move(message)); }

  bool ok() const { return !message_.has_value(); }
  const std::string& message() const {
    static const std::string kEmpty;
    return message_ ? *message_ : kEmpty;
  }
  // Prefixes context ("file.log:12: ") so an error names its place without every
  // callee having to know it.
  Status WithContext(const std::string& context) const {
    return ok() ? *this : Error(context + message());
  }

 private:
  explicit Status(std::string message) : message_(std::move(message)) {}
  std::optional<std::string> message_;
};

// A value or the Status that explains why there is none.
template <typename T>
class StatusOr {
 public:
  StatusOr(T value) : data_(std::move(value)) {}       // NOLINT: implicit by design
  StatusOr(Status status) : data_(std::move(status)) {}  // NOLINT: must be an error

  bool ok() const { return std::holds_alternative<T>(data_); }
  Status status() const { return ok() ? Status::Ok() : std::get<Status>(data_); }
  const T& value() const& { return std::get<T>(data_); }
  T& value() & { return std::get<T>(data_); }
  T&& value() && { return std::get<T>(std::move(data_)); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

 private:
  std::variant<T, Status> data_;
};

}  // namespace richmap
