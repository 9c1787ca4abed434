// The YUV420 plane layouts libcamera 0.0.3 may describe, located without a camera.
#include "drivers/camera/yuv420_layout.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace stridecam {
namespace {

constexpr int kWidth = 320, kHeight = 240;
constexpr std::size_t kStride = 384;  // padded rows, as the ISP aligns them
constexpr std::size_t kLumaBytes = kStride * kHeight;
constexpr std::size_t kChromaBytes = (kStride / 2) * (kHeight / 2);

TEST(Yuv420Layout, ThreePlanesOnOneFdAtTheirOffsets) {
  const std::vector<BufferPlane> planes = {{7, 0, kLumaBytes},
                                           {7, kLumaBytes, kChromaBytes},
                                           {7, kLumaBytes + kChromaBytes, kChromaBytes}};
  const Yuv420Planes where = locate_yuv420_planes(planes, kWidth, kHeight, kStride);
  ASSERT_TRUE(where.has_chroma);
  EXPECT_EQ(where.y.fd, 7);
  EXPECT_EQ(where.y.offset, 0u);
  EXPECT_EQ(where.u.fd, 7);
  EXPECT_EQ(where.u.offset, kLumaBytes);
  EXPECT_EQ(where.v.offset, kLumaBytes + kChromaBytes);
  EXPECT_EQ(where.chroma_stride, kStride / 2);
  EXPECT_EQ(mapped_length(planes, 7), kLumaBytes + 2 * kChromaBytes);
}

TEST(Yuv420Layout, ThreePlanesOnSeparateFds) {
  const std::vector<BufferPlane> planes = {
      {3, 64, kLumaBytes}, {4, 16, kChromaBytes}, {5, 0, kChromaBytes}};
  const Yuv420Planes where = locate_yuv420_planes(planes, kWidth, kHeight, kStride);
  ASSERT_TRUE(where.has_chroma);
  EXPECT_EQ(where.y.fd, 3);
  EXPECT_EQ(where.y.offset, 64u);
  EXPECT_EQ(where.u.fd, 4);
  EXPECT_EQ(where.u.offset, 16u);
  EXPECT_EQ(where.v.fd, 5);
  EXPECT_EQ(where.v.offset, 0u);
  EXPECT_EQ(mapped_length(planes, 3), 64 + kLumaBytes);
  EXPECT_EQ(mapped_length(planes, 4), 16 + kChromaBytes);
}

TEST(Yuv420Layout, OnePlaneHoldsYThenCbThenCr) {
  const std::vector<BufferPlane> planes = {{9, 4096, kLumaBytes + 2 * kChromaBytes}};
  const Yuv420Planes where = locate_yuv420_planes(planes, kWidth, kHeight, kStride);
  ASSERT_TRUE(where.has_chroma);
  EXPECT_EQ(where.y.offset, 4096u);
  EXPECT_EQ(where.u.fd, 9);
  EXPECT_EQ(where.u.offset, 4096 + kLumaBytes);
  EXPECT_EQ(where.v.offset, 4096 + kLumaBytes + kChromaBytes);
  EXPECT_EQ(mapped_length(planes, 9), 4096 + kLumaBytes + 2 * kChromaBytes);
}

TEST(Yuv420Layout, OddSizesRoundTheChromaUp) {
  // 5x3 at stride 8: chroma 3x2 at stride 4.
  const std::vector<BufferPlane> planes = {{1, 0, 8 * 3 + 4 * 2 + 4 + 3}};
  const Yuv420Planes where = locate_yuv420_planes(planes, 5, 3, 8);
  ASSERT_TRUE(where.has_chroma);
  EXPECT_EQ(where.u.offset, 24u);
  EXPECT_EQ(where.v.offset, 32u);
  EXPECT_EQ(where.chroma_stride, 4u);
}

TEST(Yuv420Layout, ABufferTooSmallForChromaIsLumaOnly) {
  const std::vector<BufferPlane> one = {{9, 0, kLumaBytes + kChromaBytes}};
  EXPECT_FALSE(locate_yuv420_planes(one, kWidth, kHeight, kStride).has_chroma);
  const std::vector<BufferPlane> three = {
      {7, 0, kLumaBytes}, {7, kLumaBytes, kChromaBytes}, {7, kLumaBytes + kChromaBytes, 100}};
  const Yuv420Planes where = locate_yuv420_planes(three, kWidth, kHeight, kStride);
  EXPECT_FALSE(where.has_chroma);
  EXPECT_EQ(where.y.fd, 7);  // the luma is still there
  EXPECT_FALSE(locate_yuv420_planes({}, kWidth, kHeight, kStride).has_chroma);
}

}  // namespace
}  // namespace stridecam
