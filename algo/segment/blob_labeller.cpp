#include "algo/segment/blob_labeller.hpp"

#include <algorithm>
#include <bit>

#include "algo/core/check.hpp"

namespace stridecam {
namespace {

// First x in [x, end) whose bit equals `value`, or `end`.
int find_next(const std::uint64_t* row, bool value, int x, int end) {
  while (x < end) {
    const int word = x >> 6;
    std::uint64_t bits = value ? row[word] : ~row[word];
    bits &= ~std::uint64_t{0} << (x & 63);
    if (bits != 0) return std::min(end, (word << 6) + std::countr_zero(bits));
    x = (word + 1) << 6;
  }
  return end;
}

}  // namespace

PixelBox PixelBox::clipped(const PixelBox& limit) const {
  return {std::max(x0, limit.x0), std::max(y0, limit.y0), std::min(x1, limit.x1),
          std::min(y1, limit.y1)};
}

PixelBox PixelBox::united(const PixelBox& other) const {
  if (empty()) return other;
  if (other.empty()) return *this;
  return {std::min(x0, other.x0), std::min(y0, other.y0), std::max(x1, other.x1),
          std::max(y1, other.y1)};
}

bool PixelBox::intersects(const PixelBox& other) const {
  return !clipped(other).empty();
}

Status BlobLabeller::configure(int width, int height) {
  if (width <= 0 || height <= 0) {
    return Status::error(StatusCode::kInvalidArgument, "blob labeller size %dx%d is empty", width,
                         height);
  }
  width_ = width;
  height_ = height;
  // Worst case: alternating pixels, (width + 1) / 2 runs in every row.
  const std::size_t capacity =
      static_cast<std::size_t>((width + 1) / 2) * static_cast<std::size_t>(height);
  runs_.assign(capacity, MaskRun{});
  parent_.assign(capacity, 0);
  blob_of_root_.assign(capacity, -1);
  blobs_.assign(capacity, Blob{});
  selected_.assign(capacity, 0);
  run_count_ = 0;
  blob_count_ = 0;
  return Status::ok();
}

std::int32_t BlobLabeller::find_root(std::int32_t i) {
  while (parent_[static_cast<std::size_t>(i)] != i) {
    auto& p = parent_[static_cast<std::size_t>(i)];
    p = parent_[static_cast<std::size_t>(p)];  // path halving
    i = p;
  }
  return i;
}

void BlobLabeller::unite(std::int32_t a, std::int32_t b) {
  a = find_root(a);
  b = find_root(b);
  if (a == b) return;
  if (a < b) std::swap(a, b);
  parent_[static_cast<std::size_t>(a)] = b;  // the older run stays root
}

int BlobLabeller::label(const BitMaskView& mask, bool value, const PixelBox& requested) {
  STRIDECAM_CHECK(mask.width == width_ && mask.height == height_);
  const PixelBox box = requested.clipped({0, 0, width_, height_});
  run_count_ = 0;
  blob_count_ = 0;
  if (box.empty()) return 0;
  // Set pixels touch diagonally (8-connected); clear pixels only side by side.
  const int reach = value ? 0 : 1;
  std::size_t prev_begin = 0, prev_end = 0;
  for (int y = box.y0; y < box.y1; ++y) {
    const std::uint64_t* row = mask.row(y);
    const std::size_t begin = run_count_;
    int x = box.x0;
    while (x < box.x1) {
      const int start = find_next(row, value, x, box.x1);
      if (start >= box.x1) break;
      const int stop = find_next(row, !value, start, box.x1);
      STRIDECAM_CHECK(run_count_ < runs_.size());
      const auto index = static_cast<std::int32_t>(run_count_);
      runs_[run_count_++] = {y, start, stop, -1};
      parent_[static_cast<std::size_t>(index)] = index;
      x = stop;
    }
    // Join with overlapping runs of the row above (two pointers, both sorted by x).
    std::size_t j = prev_begin;
    for (std::size_t r = begin; r < run_count_; ++r) {
      const MaskRun& cur = runs_[r];
      while (j < prev_end && runs_[j].x1 < cur.x0 + reach)
        ++j;
      for (std::size_t k = j; k < prev_end && runs_[k].x0 <= cur.x1 - reach; ++k) {
        unite(static_cast<std::int32_t>(r), static_cast<std::int32_t>(k));
      }
    }
    prev_begin = begin;
    prev_end = run_count_;
  }
  for (std::size_t r = 0; r < run_count_; ++r) {
    const std::int32_t root = find_root(static_cast<std::int32_t>(r));
    std::int32_t& blob = blob_of_root_[static_cast<std::size_t>(root)];
    if (static_cast<std::size_t>(root) == r) {
      blob = static_cast<std::int32_t>(blob_count_);
      selected_[blob_count_] = 0;
      blobs_[blob_count_++] = Blob{0, {width_, height_, 0, 0}, false};
    }
    MaskRun& run = runs_[r];
    run.blob = blob;
    Blob& b = blobs_[static_cast<std::size_t>(blob)];
    b.area_px += run.x1 - run.x0;
    b.box = {std::min(b.box.x0, run.x0), std::min(b.box.y0, run.y), std::max(b.box.x1, run.x1),
             std::max(b.box.y1, run.y + 1)};
    b.touches_edge = b.touches_edge || run.x0 == box.x0 || run.x1 == box.x1 || run.y == box.y0 ||
                     run.y + 1 == box.y1;
  }
  return static_cast<int>(blob_count_);
}

void BlobLabeller::paint_selected(const BitMaskView& mask) const {
  STRIDECAM_CHECK(mask.width == width_ && mask.height == height_);
  for (std::size_t r = 0; r < run_count_; ++r) {
    const MaskRun& run = runs_[r];
    if (selected_[static_cast<std::size_t>(run.blob)] == 0) continue;
    for (int x = run.x0; x < run.x1;) {
      const int word = x >> 6;
      const int end = std::min(run.x1, (word + 1) << 6);
      const int n = end - x;
      const std::uint64_t bits = (n == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << n) - 1))
                                 << (x & 63);
      mask.row(run.y)[word] |= bits;
      x = end;
    }
  }
}

}  // namespace stridecam
