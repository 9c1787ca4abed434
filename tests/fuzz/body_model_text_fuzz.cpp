// Fuzz target: the body-model text file and the hand-labelled route's PGM
// label image (`analyze --model`, `--labels`). First byte selects:
//   0-1: the rest is a model file (bit 0: polygons required); a model that
//        parses must format and parse again;
//   2-3: bytes 1-2 give the length L of a landmarks text that follows, the
//        rest is a PGM label image for body_model_from_labels.
#include <array>
#include <cstdint>
#include <span>
#include <string_view>

#include "algo/body/model_text_format.hpp"
#include "tests/fuzz/fuzz_check.hpp"

using stridecam::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t mode = data[0] & 3U;
  if (mode < 2) {
    const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
    auto model = stridecam::parse_body_model(text, mode == 1);
    if (!model) return 0;
    static std::array<char, stridecam::kBodyModelTextCapacity> out;
    auto length = stridecam::format_body_model(model.value(), out);
    if (!length) return 0;  // a model without polygons cannot be written: fine
    require(
        stridecam::parse_body_model(std::string_view(out.data(), length.value()), false).is_ok());
    return 0;
  }
  if (size < 3) return 0;
  const std::size_t text_length = std::min<std::size_t>(size - 3, data[1] | (data[2] << 8));
  const std::string_view landmarks(reinterpret_cast<const char*>(data + 3), text_length);
  const std::span<const std::uint8_t> pgm(data + 3 + text_length, size - 3 - text_length);
  auto view = stridecam::view_pgm(pgm);
  if (!view) return 0;
  require(view->width > 0 && view->height > 0);
  (void)stridecam::body_model_from_labels(view.value(), landmarks);
  return 0;
}
