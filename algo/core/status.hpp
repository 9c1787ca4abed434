// Errors as values (libcamera / pigweed habit): no exceptions cross a frame
// loop. A Status carries a code and one human sentence in a fixed buffer, so
// making one never allocates.
#pragma once

#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <string_view>
#include <utility>

namespace stridecam {

enum class StatusCode : std::uint8_t {
  kOk = 0,
  kInvalidArgument,     // the caller passed something unusable
  kNotFound,            // a file, device or runner that is not there
  kUnavailable,         // a device that exists but cannot be used now
  kDataLoss,            // corrupt or truncated data
  kFailedPrecondition,  // called in the wrong state (e.g. before configure())
  kResourceExhausted,   // a fixed capacity or the disk is full
  kIoError,             // the OS refused a read or write
  kEndOfStream,         // a source has no more frames (not an error for a file)
  kInternal,
};

class [[nodiscard]] Status {
 public:
  static constexpr std::size_t kMessageCapacity = 240;

  constexpr Status() = default;
  static Status ok() { return Status(); }

  // printf-style message; truncated to kMessageCapacity - 1 characters.
  [[gnu::format(printf, 2, 3)]] static Status error(StatusCode code, const char* format, ...) {
    Status s;
    s.code_ = code;
    va_list args;
    va_start(args, format);
    std::vsnprintf(s.message_, kMessageCapacity, format, args);
    va_end(args);
    return s;
  }

  bool is_ok() const { return code_ == StatusCode::kOk; }
  explicit operator bool() const { return is_ok(); }
  StatusCode code() const { return code_; }
  std::string_view message() const { return message_; }

 private:
  StatusCode code_ = StatusCode::kOk;
  char message_[kMessageCapacity] = {};
};

// A value or the Status saying why there is none. T must be default
// constructible (every fixed-size result here is).
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT(google-explicit-constructor)
  Result(Status status) : status_(status) {}     // NOLINT(google-explicit-constructor)

  bool is_ok() const { return status_.is_ok(); }
  explicit operator bool() const { return is_ok(); }
  const Status& status() const { return status_; }
  T& value() { return value_; }
  const T& value() const { return value_; }
  T& operator*() { return value_; }
  const T& operator*() const { return value_; }
  T* operator->() { return &value_; }
  const T* operator->() const { return &value_; }

 private:
  Status status_;
  T value_{};
};

}  // namespace stridecam

// Propagates a failed Status to the caller.
#define STRIDECAM_RETURN_IF_ERROR(expr)   \
  do {                                    \
    ::stridecam::Status status_ = (expr); \
    if (!status_.is_ok()) return status_; \
  } while (0)
