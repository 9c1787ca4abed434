// Per-row kernels of the segmenter's extra foreground cues, NEON paths with
// scalar twins that tests hold equal. Contrast bytes are |luma - background|
// in half-luma steps (saturated at 255), as classify_and_update writes them.
#pragma once

#include <cstdint>

namespace stridecam {

// Three vertically adjacent rows of a plane, for the 3x3 kernels.
struct ThreeRows {
  const std::uint8_t* above;
  const std::uint8_t* row;
  const std::uint8_t* below;
};

// Where the frame is brighter than the background: 0xFF, else 0.
void brighter_row_scalar(const std::uint8_t* luma, const std::uint8_t* background, int count,
                         std::uint8_t* out);
void brighter_row_neon(const std::uint8_t* luma, const std::uint8_t* background, int count,
                       std::uint8_t* out);

// The fringe test of row y: a foreground byte of `foreground` is cleared when
// its contrast is below ratio_sixteenths / 16 of the largest contrast of its
// 3x3 neighbourhood among the neighbours on the same side of the background
// (both brighter or both not). Smoothing and partial coverage spread a
// contrasty runner by a pixel that carries about a quarter of the step; its
// inner neighbour carries three quarters, so this takes the spread back
// without an erosion. A blend lies between the runner and the background, so
// a pixel brighter than the background beside a darker one is no fringe of
// it: a white shoe's upper beside its dark sole, only a little lighter than
// the wall, stays. The first and last columns are left as they are.
void reject_fringe_row_scalar(ThreeRows contrast, ThreeRows brighter, int width,
                              std::uint8_t ratio_sixteenths, std::uint8_t* foreground);
void reject_fringe_row_neon(ThreeRows contrast, ThreeRows brighter, int width,
                            std::uint8_t ratio_sixteenths, std::uint8_t* foreground);

// A cheap edge response of row y for the texture test (the input is already
// smoothed): min(255, |row[x+1] - row[x-1]| + |below[x] - above[x]|); the
// first and last columns are 0.
void gradient_row_scalar(const std::uint8_t* above, const std::uint8_t* row,
                         const std::uint8_t* below, int width, std::uint8_t* out);
void gradient_row_neon(const std::uint8_t* above, const std::uint8_t* row,
                       const std::uint8_t* below, int width, std::uint8_t* out);

// The texture test: a pixel becomes foreground (0xFF) where the background's
// edge response exceeds 1.5 times the current one (edges + edges / 2,
// saturated) by at least `min_drop`: something plain covers the wall's grain.
// The factor keeps a frame up to a third darker than the background (light
// the brightness gain has not caught up with yet) from looking covered.
// Other bytes stay as they are.
void texture_cue_row_scalar(const std::uint8_t* background_edges, const std::uint8_t* edges,
                            int count, std::uint8_t min_drop, std::uint8_t* foreground);
void texture_cue_row_neon(const std::uint8_t* background_edges, const std::uint8_t* edges,
                          int count, std::uint8_t min_drop, std::uint8_t* foreground);

// The texture test with the vertical term taken on one side of the pixel at a
// time, |below - row| and then |row - above| (the across-row term alike): a
// pixel becomes foreground only where the texture drops both ways. The
// central difference of gradient_row reads the rows around a pixel, not the
// pixel, so the row just below a plain, dark sole over a horizontal edge of
// the background (the deck's) "loses" its edge to the sole; one side then
// keeps it. Built from the two kernels above (the twins from their twins).
// The rows point at the first output column and are read one column beyond
// each end; `scratch` holds 4 x count + 4 bytes. Other bytes stay as they are.
void two_sided_texture_cue_row_scalar(ThreeRows luma, ThreeRows background, int count,
                                      std::uint8_t min_drop, std::uint8_t* scratch,
                                      std::uint8_t* foreground);
void two_sided_texture_cue_row_neon(ThreeRows luma, ThreeRows background, int count,
                                    std::uint8_t min_drop, std::uint8_t* scratch,
                                    std::uint8_t* foreground);

// Q7 means to rounded 8-bit luma: (mean + 64) >> 7, clamped to 0..255.
void mean_to_luma_row_scalar(const std::int16_t* mean_q7, int count, std::uint8_t* luma);
void mean_to_luma_row_neon(const std::int16_t* mean_q7, int count, std::uint8_t* luma);

}  // namespace stridecam
