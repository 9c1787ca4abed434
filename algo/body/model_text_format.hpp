// The body-model file format: plain text, one item per line, '#' comments.
// Pure string functions; the caller reads and writes the files.
//
//   stridecam-body-model 1
//   size <width_px> <height_px>          processing resolution of the coordinates
//   facing right|left                    the way the toes point
//   landmark <name> <x_px> <y_px>        all 12: neck lumbosacral r_hip l_hip
//                                        r_knee l_knee r_ankle l_ankle r_heel
//                                        l_heel r_toe l_toe
//   polygon <segment> <n> <x1> <y1> ... <xn> <yn>
//                                        1..3 convex polygons per segment:
//                                        trunk pelvis r_thigh l_thigh r_shank
//                                        l_shank r_foot l_foot (vertices in
//                                        either order; stored with a positive area)
//
// The hand-labelled route (the paper's manual model, section 2.3) is the same
// file without polygon lines plus a label image (8-bit PGM, same size, pixel
// value = the paper's segment number 1..8, 0 = none): see
// body_model_from_labels().
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "algo/body/body_model.hpp"
#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"

namespace stridecam {

// Upper bound of format_body_model()'s output, for sizing the buffer.
inline constexpr std::size_t kBodyModelTextCapacity = 8192;

// Writes the model as text into `out`; returns the number of characters.
Result<std::size_t> format_body_model(const BodyModel& model, std::span<char> out);

// Parses a model file. With `require_polygons` false, polygon lines may be
// absent (the landmarks file of the hand-labelled route).
Result<BodyModel> parse_body_model(std::string_view text, bool require_polygons = true);

// A view of the pixels of a binary PGM (P5, maxval <= 255) held in `bytes`.
Result<ConstGrayView> view_pgm(std::span<const std::uint8_t> bytes);

// The paper's manual model: each segment is the convex hull of its labelled
// pixels (labels 1..8 in the paper's order), reduced to at most
// ConvexPolygon::kMaxVertices vertices; joints and landmarks come from
// `landmarks_text` (parse_body_model format, polygons not needed).
Result<BodyModel> body_model_from_labels(ConstGrayView labels, std::string_view landmarks_text);

}  // namespace stridecam
