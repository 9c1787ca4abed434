// The chroma OpenCV's COLOR_BGR2YUV_I420 gives one colour (BT.601 studio
// range, its rounding), for tests that check Cb/Cr planes against a colour.
#pragma once

namespace stridecam::testing {

inline int cb_of(int b, int g, int r) {
  return ((-38 * r - 74 * g + 112 * b + 128) >> 8) + 128;
}
inline int cr_of(int b, int g, int r) {
  return ((112 * r - 94 * g - 18 * b + 128) >> 8) + 128;
}

}  // namespace stridecam::testing
