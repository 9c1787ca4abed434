// Allocation-free text formatting for the device's files: fixed-point numbers
// written into a caller's buffer (printf's %f may allocate and is locale-bound).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace stridecam::contract {

class LineBuilder {
 public:
  explicit LineBuilder(std::span<char> buffer) : buffer_(buffer) {}

  LineBuilder& text(std::string_view s);
  LineBuilder& ch(char c);
  LineBuilder& u64(std::uint64_t value);
  // `value` rounded to `decimals` (0-6) places; NaN and infinities become empty.
  LineBuilder& fixed(double value, int decimals);

  std::string_view view() const { return {buffer_.data(), used_}; }
  bool overflowed() const { return overflowed_; }

 private:
  std::span<char> buffer_;
  std::size_t used_ = 0;
  bool overflowed_ = false;
};

}  // namespace stridecam::contract
