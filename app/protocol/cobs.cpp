#include "app/protocol/cobs.hpp"

namespace stridecam::protocol {

std::optional<std::size_t> cobs_encode(std::span<const std::uint8_t> raw,
                                       std::span<std::uint8_t> out) {
  if (out.size() < cobs_max_encoded_size(raw.size())) return std::nullopt;
  std::size_t code_index = 0;
  std::size_t write = 1;
  std::uint8_t code = 1;
  for (std::uint8_t b : raw) {
    if (b != 0) {
      out[write++] = b;
      ++code;
    }
    if (b == 0 || code == 0xFF) {
      out[code_index] = code;
      code_index = write++;
      code = 1;
    }
  }
  out[code_index] = code;
  return write;
}

std::optional<std::size_t> cobs_decode(std::span<const std::uint8_t> encoded,
                                       std::span<std::uint8_t> out) {
  std::size_t read = 0;
  std::size_t write = 0;
  while (read < encoded.size()) {
    const std::uint8_t code = encoded[read++];
    if (code == 0) return std::nullopt;
    const std::size_t run = code - 1U;
    if (read + run > encoded.size() || write + run > out.size()) return std::nullopt;
    for (std::size_t i = 0; i < run; ++i) {
      if (encoded[read] == 0) return std::nullopt;
      out[write++] = encoded[read++];
    }
    // A code below 0xFF stands for a zero, except at the very end of the block.
    if (code != 0xFF && read < encoded.size()) {
      if (write >= out.size()) return std::nullopt;
      out[write++] = 0;
    }
  }
  return write;
}

}  // namespace stridecam::protocol
