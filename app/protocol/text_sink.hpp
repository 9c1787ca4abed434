// printf-style appending into a fixed character buffer: formatting a packet
// for the decode command allocates nothing. Output past the capacity is
// dropped and reported by truncated().
#pragma once

#include <array>
#include <cstdarg>
#include <cstddef>
#include <cstdio>
#include <string_view>

namespace stridecam::protocol {

class TextSink {
 public:
  static constexpr std::size_t kCapacity = 4096;

  [[gnu::format(printf, 2, 3)]] void append(const char* format, ...) {
    if (length_ >= kCapacity - 1) {
      truncated_ = true;
      return;
    }
    va_list args;
    va_start(args, format);
    const int n = std::vsnprintf(buffer_.data() + length_, kCapacity - length_, format, args);
    va_end(args);
    if (n < 0) return;
    const auto wanted = static_cast<std::size_t>(n);
    if (length_ + wanted >= kCapacity) {
      truncated_ = true;
      length_ = kCapacity - 1;
    } else {
      length_ += wanted;
    }
  }
  void clear() {
    length_ = 0;
    truncated_ = false;
    buffer_[0] = '\0';
  }
  std::string_view view() const { return {buffer_.data(), length_}; }
  const char* c_str() const { return buffer_.data(); }
  bool truncated() const { return truncated_; }

 private:
  std::array<char, kCapacity> buffer_{};
  std::size_t length_ = 0;
  bool truncated_ = false;
};

}  // namespace stridecam::protocol
