#include "algo/track/belt_direction.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

namespace stridecam {
namespace {

// Rows within this many of the belt's row count as on the belt.
constexpr int kOnBeltRows = 2;

// Adds the columns of row y's set bits to *sum_x and their number to *count.
void add_row_columns(const BitMaskView& mask, int y, double* sum_x, int* count) {
  const std::uint64_t* words = mask.row(y);
  const int used = (mask.width + 63) / 64;
  for (int w = 0; w < used; ++w) {
    std::uint64_t bits = words[w];
    while (bits != 0) {
      *sum_x += 64 * w + std::countr_zero(bits);
      ++*count;
      bits &= bits - 1;
    }
  }
}

}  // namespace

void BeltDirection::configure(float max_step_px, float min_travel_px, int min_steps) {
  max_step_px_ = max_step_px;
  min_travel_px_ = min_travel_px;
  min_steps_ = min_steps;
  reset();
}

void BeltDirection::reset() {
  previous_bottom_ = -1;
  rows_ = {};
  previous_lower_ = -1;
  ankles_ = {};
}

void BeltDirection::add_step(float step, Travel* travel) const {
  if (std::abs(step) > max_step_px_) return;  // a foot landing or leaving, not the belt
  travel->px += step;
  ++travel->steps;
}

void BeltDirection::observe(const BitMaskView& silhouette, RowRange rows, float floor_row) {
  const int bottom = rows.last - 1;
  if (rows.first >= rows.last || floor_row < 0 ||
      static_cast<float>(bottom) < floor_row - static_cast<float>(kOnBeltRows)) {
    previous_bottom_ = -1;  // no foot on the belt
    return;
  }
  double sum_x = 0;
  int count = 0;
  add_row_columns(silhouette, bottom, &sum_x, &count);
  if (bottom - 1 >= rows.first) add_row_columns(silhouette, bottom - 1, &sum_x, &count);
  if (count == 0) {
    previous_bottom_ = -1;
    return;
  }
  const auto x = static_cast<float>(sum_x / count);
  if (previous_bottom_ >= 0 && std::abs(bottom - previous_bottom_) <= 1)
    add_step(x - previous_x_, &rows_);
  previous_x_ = x;
  previous_bottom_ = bottom;
}

void BeltDirection::observe_ankles(Point2f first, Point2f second) {
  const int lower = second.y > first.y ? 1 : 0;
  const float x = lower == 1 ? second.x : first.x;
  if (lower == previous_lower_) add_step(x - previous_ankle_x_, &ankles_);
  previous_lower_ = lower;
  previous_ankle_x_ = x;
}

std::optional<Facing> BeltDirection::facing_of(const Travel& travel) const {
  if (travel.steps < min_steps_ || std::abs(travel.px) < min_travel_px_) return std::nullopt;
  // Carried to the right: the runner faces left.
  return travel.px > 0 ? Facing::kLeft : Facing::kRight;
}

std::optional<Facing> BeltDirection::facing() const {
  if (const std::optional<Facing> rows = facing_of(rows_)) return rows;
  return facing_of(ankles_);
}

}  // namespace stridecam
