#include "drivers/camera/y4m_file_source.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tests/support/run_command.hpp"

namespace stridecam {
namespace {

std::string write_clip(const std::string& name, const std::string& header, int frames,
                       std::size_t frame_bytes, std::size_t cut = 0) {
  const std::string path = testing::fresh_test_dir("y4m_" + name) + "/clip.y4m";
  std::string data = header + "\n";
  for (int f = 0; f < frames; ++f) {
    data += "FRAME\n";
    for (std::size_t i = 0; i < frame_bytes; ++i)
      data += static_cast<char>((f * 31 + i) & 0xFF);
  }
  data.resize(data.size() - cut);
  std::ofstream(path, std::ios::binary) << data;
  return path;
}

TEST(Y4mFileSource, ReadsEveryFramesLumaWithRateAndCount) {
  const auto path =
      write_clip("ok", "YUV4MPEG2 W8 H4 F60000:1001 Ip A1:1 C420jpeg", 5, 8 * 4 + 2 * 4 * 2);
  auto src = Y4mFileSource::open(path);
  ASSERT_TRUE(src.is_ok()) << src.status().message();
  EXPECT_EQ((*src)->info().width, 8);
  EXPECT_EQ((*src)->info().height, 4);
  EXPECT_NEAR((*src)->info().fps, 59.94, 0.01);
  EXPECT_EQ((*src)->info().frame_count, 5);
  Frame frame;
  for (int f = 0; f < 5; ++f) {
    ASSERT_TRUE((*src)->next(frame).is_ok());
    EXPECT_EQ(frame.sequence, static_cast<std::uint64_t>(f));
    EXPECT_EQ(frame.luma.at(0, 0), static_cast<std::uint8_t>(f * 31));
    EXPECT_EQ(frame.luma.at(3, 1), static_cast<std::uint8_t>(f * 31 + 11));  // Y only: row stride 8
  }
  EXPECT_EQ((*src)->next(frame).code(), StatusCode::kEndOfStream);
}

// Frames of a 5x3 clip (odd sizes: chroma 3x2) whose planes hold one value
// each, different per plane and per frame.
std::uint8_t luma_value(int f) {
  return static_cast<std::uint8_t>(10 + f);
}
std::uint8_t cb_value(int f) {
  return static_cast<std::uint8_t>(100 + 3 * f);
}
std::uint8_t cr_value(int f) {
  return static_cast<std::uint8_t>(200 - 5 * f);
}

std::string write_flat_planes_clip(const std::string& colour, int frames) {
  const std::string path = testing::fresh_test_dir("y4m_planes_" + colour) + "/clip.y4m";
  std::string data = "YUV4MPEG2 W5 H3 F30:1 C" + colour + "\n";
  for (int f = 0; f < frames; ++f) {
    data += "FRAME\n";
    data.append(5 * 3, static_cast<char>(luma_value(f)));
    data.append(3 * 2, static_cast<char>(cb_value(f)));
    data.append(3 * 2, static_cast<char>(cr_value(f)));
  }
  std::ofstream(path, std::ios::binary) << data;
  return path;
}

void expect_plane(ConstGrayView plane, int width, int height, std::uint8_t value,
                  const char* name) {
  ASSERT_FALSE(plane.empty()) << name;
  EXPECT_EQ(plane.width, width) << name;
  EXPECT_EQ(plane.height, height) << name;
  EXPECT_EQ(plane.stride, width) << name;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      ASSERT_EQ(plane.at(x, y), value) << name << " at " << x << "," << y;
}

TEST(Y4mFileSource, Every420VariantGivesItsCbAndCrPlanesAtHalfSize) {
  for (const char* colour : {"420jpeg", "420mpeg2", "420paldv", "420"}) {
    SCOPED_TRACE(colour);
    auto src = Y4mFileSource::open(write_flat_planes_clip(colour, 3));
    ASSERT_TRUE(src.is_ok()) << src.status().message();
    EXPECT_EQ((*src)->info().frame_count, 3);
    Frame frame;
    for (int f = 0; f < 3; ++f) {
      ASSERT_TRUE((*src)->next(frame).is_ok());
      expect_plane(frame.luma, 5, 3, luma_value(f), "Y");
      expect_plane(frame.u, 3, 2, cb_value(f), "Cb");
      expect_plane(frame.v, 3, 2, cr_value(f), "Cr");
      const ConstYuvView yuv = frame.yuv();
      EXPECT_TRUE(yuv.has_chroma());
      EXPECT_EQ(yuv.u.data, frame.u.data);
      EXPECT_EQ(yuv.v.data, frame.v.data);
    }
    EXPECT_EQ((*src)->next(frame).code(), StatusCode::kEndOfStream);
  }
}

TEST(Y4mFileSource, MonoStreamsHaveNoChroma) {
  const auto path = write_clip("mono", "YUV4MPEG2 W6 H2 F30:1 Cmono", 3, 12);
  auto src = Y4mFileSource::open(path);
  ASSERT_TRUE(src.is_ok());
  EXPECT_EQ((*src)->info().frame_count, 3);
  Frame frame;
  // A frame that held another source's chroma before must not keep it.
  frame.u = frame.v = {reinterpret_cast<const std::uint8_t*>(path.data()), 1, 1, 1};
  for (int f = 0; f < 3; ++f) {
    ASSERT_TRUE((*src)->next(frame).is_ok());
    EXPECT_EQ(frame.luma.at(5, 1), static_cast<std::uint8_t>(f * 31 + 11));
    EXPECT_TRUE(frame.u.empty());
    EXPECT_TRUE(frame.v.empty());
    EXPECT_FALSE(frame.yuv().has_chroma());
  }
  EXPECT_EQ((*src)->next(frame).code(), StatusCode::kEndOfStream);
}

TEST(Y4mFileSource, TruncatedLastFrameIsDataLoss) {
  const auto path = write_clip("cut", "YUV4MPEG2 W8 H4 F30:1 C420jpeg", 3, 48, 5);
  auto src = Y4mFileSource::open(path);
  ASSERT_TRUE(src.is_ok());
  Frame frame;
  ASSERT_TRUE((*src)->next(frame).is_ok());
  ASSERT_TRUE((*src)->next(frame).is_ok());
  const Status s = (*src)->next(frame);
  EXPECT_EQ(s.code(), StatusCode::kDataLoss);
  EXPECT_NE(s.message().find("truncated"), std::string_view::npos);
}

TEST(Y4mFileSource, RejectsBadHeaders) {
  for (const char* header : {"YUV4MPEG2 W0 H4 F30:1", "YUV4MPEG2 W8 H4 F0:1",
                             "YUV4MPEG2 W8 H4 F30:1 C444", "NOTAY4M W8 H4",
                             // So slow that frame timestamps (ns) would overflow (found by
                             // tests/fuzz/y4m_reader_fuzz).
                             "YUV4MPEG2 W8 H4 F1:2000000000"}) {
    const auto path = write_clip("bad", header, 1, 48);
    EXPECT_FALSE(Y4mFileSource::open(path).is_ok()) << header;
  }
}

TEST(Y4mFileSource, AGivenRateReplacesABrokenHeaderRate) {
  for (const char* header : {"YUV4MPEG2 W8 H4 F0:1", "YUV4MPEG2 W8 H4 F30:0", "YUV4MPEG2 W8 H4"}) {
    const auto path = write_clip("rate", header, 2, 48);
    const auto refused = Y4mFileSource::open(path);
    ASSERT_FALSE(refused.is_ok()) << header;
    EXPECT_NE(refused.status().message().find("invalid frame rate"), std::string_view::npos);
    EXPECT_NE(refused.status().message().find("give it with --fps"), std::string_view::npos);
    auto src = Y4mFileSource::open(path, 60.0);
    ASSERT_TRUE(src.is_ok()) << header << ": " << src.status().message();
    EXPECT_DOUBLE_EQ((*src)->info().fps, 60.0);
    Frame frame;
    ASSERT_TRUE((*src)->next(frame).is_ok());
    ASSERT_TRUE((*src)->next(frame).is_ok());
    EXPECT_EQ(frame.timestamp_ns, 16666666);
  }
}

TEST(Y4mFileSource, MissingFileIsNotFound) {
  EXPECT_EQ(Y4mFileSource::open("/nonexistent/clip.y4m").status().code(), StatusCode::kNotFound);
}

}  // namespace
}  // namespace stridecam
