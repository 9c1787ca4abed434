#include "app/contract/line_builder.hpp"

#include <cmath>

namespace stridecam::contract {

LineBuilder& LineBuilder::text(std::string_view s) {
  for (char c : s)
    ch(c);
  return *this;
}

LineBuilder& LineBuilder::ch(char c) {
  if (used_ < buffer_.size()) {
    buffer_[used_++] = c;
  } else {
    overflowed_ = true;
  }
  return *this;
}

LineBuilder& LineBuilder::u64(std::uint64_t value) {
  char digits[20];
  int n = 0;
  do {
    digits[n++] = static_cast<char>('0' + value % 10);
    value /= 10;
  } while (value != 0);
  while (n > 0)
    ch(digits[--n]);
  return *this;
}

LineBuilder& LineBuilder::fixed(double value, int decimals) {
  if (!std::isfinite(value)) return *this;
  if (decimals < 0) decimals = 0;
  if (decimals > 6) decimals = 6;
  std::uint64_t scale = 1;
  for (int i = 0; i < decimals; ++i)
    scale *= 10;
  const double scaled = std::round(std::fabs(value) * static_cast<double>(scale));
  if (scaled >= 1e18) return *this;  // out of range: leave the field empty
  const auto units = static_cast<std::uint64_t>(scaled);
  if (value < 0 && units != 0) ch('-');
  u64(units / scale);
  if (decimals > 0) {
    ch('.');
    std::uint64_t frac = units % scale;
    for (std::uint64_t div = scale / 10; div > 0; div /= 10) {
      ch(static_cast<char>('0' + frac / div));
      frac %= div;
    }
  }
  return *this;
}

}  // namespace stridecam::contract
