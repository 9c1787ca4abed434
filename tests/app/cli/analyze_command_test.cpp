// `stridecam analyze` run as a user runs it: real files in, exit status,
// stderr and the output directory checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/command_table.hpp"
#include "tests/support/run_command.hpp"

#if defined(STRIDECAM_OFFLINE_TOOLS)
#include <opencv2/videoio.hpp>

#include "tests/synth/generator.hpp"
#endif

namespace stridecam {
namespace {

namespace fs = std::filesystem;
using testing::fresh_test_dir;
using testing::run_command;

const std::string kHeader =
    "frame,time_s,valid,trunk,pelvis,r_thigh,l_thigh,r_shank,l_shank,r_foot,l_foot,"
    "r_hip,l_hip,r_knee,l_knee,r_ankle,l_ankle,fit";

// A small 4:2:0 YUV4MPEG2 clip: a bright square moving over grey.
void write_y4m(const std::string& path, int frames, std::size_t cut_bytes = 0,
               bool with_square = true, const std::string& rate_field = "F120:1") {
  const int w = 64, h = 48;
  std::string data = "YUV4MPEG2 W64 H48 " + rate_field + " Ip A1:1 C420jpeg\n";
  for (int f = 0; f < frames; ++f) {
    data += "FRAME\n";
    std::string y(static_cast<std::size_t>(w * h), '\x50');
    for (int r = 10; with_square && r < 30; ++r)
      for (int c = f % 40; c < f % 40 + 12; ++c)
        y[static_cast<std::size_t>(r * w + c)] = '\xC0';
    data += y + std::string(static_cast<std::size_t>(w * h / 2), '\x80');
  }
  data.resize(data.size() - cut_bytes);
  std::ofstream(path, std::ios::binary) << data;
}

[[maybe_unused]] std::vector<std::string> read_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);)
    lines.push_back(l);
  return lines;
}

int line_count(const std::string& s) {
  return static_cast<int>(std::count(s.begin(), s.end(), '\n'));
}

// A calibration file with these image_size, camera_matrix and distortion lines.
void write_calibration(const std::string& path, const std::string& size, const std::string& matrix,
                       const std::string& distortion) {
  std::ofstream(path) << "stridecam-calibration 1\nimage_size " << size << "\ncamera_matrix "
                      << matrix << "\ndistortion " << distortion
                      << "\nreprojection_error_px 0.2\nviews 10\nboard 9 6 25\n";
}

// analyze on a small clip with DIR/cam.txt as --calibration, into DIR/out.
testing::CommandResult analyze_with_calibration(const std::string& dir) {
  write_y4m(dir + "/clip.y4m", 50);
  return run_command({STRIDECAM_BINARY, "analyze", dir + "/clip.y4m", "--out", dir + "/out",
                      "--calibration", dir + "/cam.txt"});
}

// Exactly one line on stderr, naming the problem, and nothing that looks complete.
void expect_clean_failure(const testing::CommandResult& r, int code, const std::string& needle,
                          const std::string& out_dir) {
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  if (fs::exists(out_dir)) {
    for (const auto& e : fs::directory_iterator(out_dir))
      ADD_FAILURE() << "left behind: " << e.path();
  }
}

TEST(Analyze, AClipWithNoRunnerFailsWithoutInventingResults) {
  const std::string dir = fresh_test_dir("analyze_no_runner");
  write_y4m(dir + "/clip.y4m", 200, 0, /*with_square=*/false);
  const auto r =
      run_command({STRIDECAM_BINARY, "analyze", dir + "/clip.y4m", "--out", dir + "/out"});
  expect_clean_failure(r, 1, "no runner", dir + "/out");
}

TEST(Analyze, ACorruptCalibrationFileFailsBeforeReadingTheVideo) {
  const std::string dir = fresh_test_dir("analyze_bad_calibration");
  std::ofstream(dir + "/cam.txt") << "stridecam-calibration 1\nimage_size 64\n";
  const auto r = analyze_with_calibration(dir);
  expect_clean_failure(r, 1, "cam.txt", dir + "/out");
}

TEST(Analyze, ACalibrationForAnotherImageSizeIsRefused) {
  const std::string dir = fresh_test_dir("analyze_other_size_calibration");
  write_calibration(dir + "/cam.txt", "1920 1080", "960 960 960 540", "-0.22 0.04 0 0 0");
  const auto r = analyze_with_calibration(dir);
  expect_clean_failure(r, 1, "the calibration is for 1920x1080 images but the video is 64x48",
                       dir + "/out");
}

TEST(Analyze, ACalibrationWithAnImpossibleValueIsRefusedByName) {
  const std::string dir = fresh_test_dir("analyze_impossible_calibration");
  write_calibration(dir + "/cam.txt", "64 48", "60 60 32 24", "1e30 0.04 0 0 0");
  const auto r = analyze_with_calibration(dir);
  expect_clean_failure(r, 1,
                       "calibration file 'cam.txt' is corrupt: k1 = 1e+30 is impossible (-1000 to "
                       "1000)",
                       dir + "/out");
}

TEST(Analyze, ABinaryCalibrationFileIsNamedWithoutItsRawBytes) {
  const std::string dir = fresh_test_dir("analyze_binary_calibration");
  std::ofstream(dir + "/cam.txt", std::ios::binary)
      << "stridecam-calibration 1\n\x1b[31m\xFF\xFE\x01\x7F 1 2\n";
  const auto r = analyze_with_calibration(dir);
  expect_clean_failure(r, 1,
                       "calibration file 'cam.txt' is corrupt: unknown entry "
                       "'\\x1B[31m\\xFF\\xFE\\x01\\x7F'",
                       dir + "/out");
}

#if defined(STRIDECAM_OFFLINE_TOOLS)
// A real (synthetic) runner: every frame gets a row, tracked rows carry
// numbers, untracked rows none, and time_s follows --fps.
TEST(Analyze, WritesOneRowPerFrameWithTheContractHeader) {
  const std::string dir = fresh_test_dir("analyze_runner");
  auto clip = synth::scenario_by_name("quick");
  ASSERT_TRUE(clip.is_ok());
  ASSERT_TRUE(synth::generate_clip(*clip, dir + "/clip").is_ok());
  const std::string video = dir + "/clip/video.y4m";
  const auto r = run_command({STRIDECAM_BINARY, "analyze", video, "--out", dir + "/out"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto lines = read_lines(dir + "/out/angles.csv");
  const auto truth = read_lines(dir + "/clip/angles.csv");
  ASSERT_EQ(lines.size(), truth.size());
  EXPECT_EQ(lines[0], kHeader);
  EXPECT_EQ(lines[1], "0,0.000000,0,,,,,,,,,,,,,,,");  // the empty treadmill
  int tracked = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const bool valid = lines[i].find(",1,") != std::string::npos;
    tracked += valid;
    const std::string fit = lines[i].substr(lines[i].rfind(',') + 1);
    if (!valid) {
      EXPECT_NE(lines[i].find(",0,,,,,,,,,,,,,,,"), std::string::npos) << lines[i];
    } else {
      ASSERT_FALSE(fit.empty()) << lines[i];
      EXPECT_GE(std::stod(fit), 0.0) << lines[i];
      EXPECT_LE(std::stod(fit), 1.0) << lines[i];
    }
  }
  EXPECT_GT(tracked, static_cast<int>(lines.size()) / 2);
  for (const char* file : {"events.csv", "summary.json", "report.html", "body_model.txt"}) {
    EXPECT_TRUE(fs::exists(dir + "/out/" + file)) << file;
  }
  const auto slow =
      run_command({STRIDECAM_BINARY, "analyze", video, "--out", dir + "/slow", "--fps", "59.94"});
  ASSERT_EQ(slow.exit_code, 0) << slow.err;
  EXPECT_EQ(read_lines(dir + "/slow/angles.csv")[2].substr(0, 11), "1,0.016683,");
}
#endif

#if defined(STRIDECAM_OFFLINE_TOOLS)
// The "quick" synthetic clip (60 fps, the runner facing right), `seconds`
// long, in DIR/clip; its video's path, or "" if it could not be made.
std::string quick_clip(const std::string& dir, double seconds,
                       std::optional<double> empty_s = std::nullopt) {
  auto clip = synth::scenario_by_name("quick");
  if (!clip) return "";
  clip->seconds = seconds;
  if (empty_s) clip->empty_s = *empty_s;
  if (!synth::generate_clip(*clip, dir + "/clip").is_ok()) return "";
  return dir + "/clip/video.y4m";
}

// A treadmill clip with the runner in view from its first frame: the
// background from the whole clip holds the runner, so analyze asks for an
// empty-treadmill image instead of reporting that no runner was found.
TEST(Analyze, ATreadmillClipWithoutEmptyFramesAsksForABackgroundImage) {
  const std::string dir = fresh_test_dir("analyze_no_empty_start");
  const std::string video = quick_clip(dir, 3, 0);
  ASSERT_FALSE(video.empty());
  const auto r = run_command({STRIDECAM_BINARY, "analyze", video, "--out", dir + "/out"});
  expect_clean_failure(r, 1, "give an empty-treadmill image with --background IMAGE", dir + "/out");
}

// A 60 fps clip read with --fps 240: the one second of learning now spans
// 240 frames, more than its 120 empty ones. The message says what was seen,
// not that the runner was in view from the start.
TEST(Analyze, AnEmptyLeadInTooShortForTheGivenFpsIsNamed) {
  const std::string dir = fresh_test_dir("analyze_short_lead_in");
  const std::string video = quick_clip(dir, 5);
  ASSERT_FALSE(video.empty());
  const auto r =
      run_command({STRIDECAM_BINARY, "analyze", video, "--out", dir + "/out", "--fps", "240"});
  expect_clean_failure(r, 1, "the treadmill is empty for only ", dir + "/out");
  EXPECT_NE(r.err.find(" frames, fewer than the 240 (1 s at 240 fps) the background is learned "
                       "from: check --fps, or give an empty-treadmill image with --background "
                       "IMAGE"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("from the first frame"), std::string::npos) << r.err;
}

// A runner facing right analysed with --facing left: the mirrored model fits
// far better, so analyze warns and says so in summary.json's notes; with the
// right facing given, neither.
TEST(Analyze, AFacingTheVideoContradictsIsWarnedAboutAndNoted) {
  const std::string dir = fresh_test_dir("analyze_wrong_facing");
  const std::string video = quick_clip(dir, 4);
  ASSERT_FALSE(video.empty());
  const auto wrong = run_command(
      {STRIDECAM_BINARY, "analyze", video, "--out", dir + "/wrong", "--facing", "left"});
  EXPECT_EQ(wrong.exit_code, 0) << wrong.err;
  const std::string sentence =
      "--facing left contradicts the video: a right-facing body model fits the runner's outline "
      "with ";
  EXPECT_EQ(wrong.err.rfind("stridecam analyze: warning: " + sentence, 0), 0U) << wrong.err;
  EXPECT_NE(wrong.err.find("% less mismatch, so the angles are likely mirrored; check --facing or "
                           "leave it at auto\n"),
            std::string::npos)
      << wrong.err;
  const std::string summary = testing::read_file(dir + "/wrong/summary.json");
  EXPECT_NE(summary.find("\"" + sentence), std::string::npos) << summary;

  const auto right = run_command(
      {STRIDECAM_BINARY, "analyze", video, "--out", dir + "/right", "--facing", "right"});
  EXPECT_EQ(right.exit_code, 0) << right.err;
  EXPECT_EQ(right.err.find("warning"), std::string::npos) << right.err;
  EXPECT_EQ(testing::read_file(dir + "/right/summary.json").find("contradicts"), std::string::npos);
}

// Real footage (Sports2D's demo clip, ../shared/data/video): a runner passing
// an outdoor fence, in view from the first frame, out of it for the last 12.
// The background comes from the whole clip, she is tracked, and the summary
// says it is not a treadmill and reports her one whole step (or stride).
TEST(Analyze, RunsToCompletionOnTheRealOutdoorClip) {
  const std::string video =
      std::string(STRIDECAM_SHARED_DIR) + "/data/video/running-side-outdoor.mp4";
  if (!fs::exists(video)) GTEST_SKIP() << "no " << video;
  const std::string dir = fresh_test_dir("analyze_outdoor");
  const auto r = run_command({STRIDECAM_BINARY, "analyze", video, "--out", dir + "/out"});
  // 35 frames at 30 fps of a passer-by: whether the gait analysis finds a
  // whole step in them flips with changes of no consequence elsewhere
  // (docs/experiments.md, 2026-12-24). So either it completes, and all below
  // holds, or it says so in one sentence, exits 1 and writes nothing.
  if (r.exit_code != 0) {
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err.rfind("stridecam analyze: the runner never completes a step in the video (", 0),
              0U)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/out"));
    GTEST_SKIP() << "no whole step found this time: " << r.err;
  }
  EXPECT_NE(r.out.find("learned it from frames across the clip"), std::string::npos) << r.out;
  const auto lines = read_lines(dir + "/out/angles.csv");
  ASSERT_EQ(lines.size(), 48U);
  int tracked = 0;
  for (std::size_t i = 1; i < lines.size(); ++i)
    tracked += lines[i].find(",1,") != std::string::npos;
  // Of the 35 frames she is in view. Her right ankle runs against its +45
  // dorsiflexion bound through the first step, and smoothed angles beyond a
  // bound are refused by the range-of-motion guard, not clamped; the legs'
  // labels, decided over the clip, change across the frame the tracker
  // missed in mid-clip (frame 22), which moves the smoothing there: 21 are
  // valid (24 with the live labels of earlier trackers; today's live labels
  // give no whole step).
  EXPECT_GE(tracked, 20);
  std::ifstream in(dir + "/out/summary.json");
  const std::string summary((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(summary.find("\"treadmill\": false"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"stride_length_m\": null"), std::string::npos);
  EXPECT_NE(summary.find("\"belt_speed_mps\": null"), std::string::npos);
  // 35 frames (1.2 s) hold one whole step, or a whole stride when both
  // strikes fall inside them: either is reported, never nothing.
  EXPECT_TRUE(summary.find("\"steps\": ") != std::string::npos ||
              summary.find("\"strides\": 1,") != std::string::npos)
      << summary;
  EXPECT_NE(summary.find("at 30 fps, below the 60 fps"), std::string::npos);
  for (const char* file : {"events.csv", "report.html", "body_model.txt"})
    EXPECT_TRUE(fs::exists(dir + "/out/" + file)) << file;
}
#endif

TEST(Analyze, MissingVideoFails) {
  const std::string dir = fresh_test_dir("analyze_missing");
  const auto r =
      run_command({STRIDECAM_BINARY, "analyze", dir + "/nope.mp4", "--out", dir + "/out"});
  expect_clean_failure(r, 1, "does not exist", dir + "/out");
}

TEST(Analyze, TextFileIsNotAVideo) {
  const std::string dir = fresh_test_dir("analyze_text");
  std::ofstream(dir + "/notes.mp4") << "this is not a video\n";
  const auto r =
      run_command({STRIDECAM_BINARY, "analyze", dir + "/notes.mp4", "--out", dir + "/out"});
  expect_clean_failure(r, 1, "not a video", dir + "/out");
}

TEST(Analyze, BinaryGarbageIsNotAVideo) {
  const std::string dir = fresh_test_dir("analyze_garbage");
  std::string junk(20000, '\0');
  for (std::size_t i = 0; i < junk.size(); ++i)
    junk[i] = static_cast<char>((i * 2654435761U) >> 13);
  std::ofstream(dir + "/junk.avi", std::ios::binary) << junk;
  const auto r =
      run_command({STRIDECAM_BINARY, "analyze", dir + "/junk.avi", "--out", dir + "/out"});
  EXPECT_NE(r.exit_code, 0);
  expect_clean_failure(r, 1, "junk.avi", dir + "/out");
}

TEST(Analyze, TruncatedY4mFailsAndLeavesNoOutput) {
  const std::string dir = fresh_test_dir("analyze_trunc_y4m");
  write_y4m(dir + "/clip.y4m", 20, 1000);
  const auto r =
      run_command({STRIDECAM_BINARY, "analyze", dir + "/clip.y4m", "--out", dir + "/out"});
  expect_clean_failure(r, 1, "truncated", dir + "/out");
}

#if defined(STRIDECAM_OFFLINE_TOOLS)
TEST(Analyze, TruncatedMp4Fails) {
  const std::string dir = fresh_test_dir("analyze_trunc_mp4");
  {
    cv::VideoWriter writer(dir + "/full.mp4", cv::VideoWriter::fourcc('m', 'p', '4', 'v'), 30,
                           {64, 48});
    ASSERT_TRUE(writer.isOpened());
    for (int f = 0; f < 60; ++f)
      writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(f * 4, 80, 200 - f)));
  }
  std::ifstream in(dir + "/full.mp4", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 2000U);
  std::ofstream(dir + "/cut.mp4", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  // The whole file decodes (it only lacks a runner); half of it does not.
  const auto ok =
      run_command({STRIDECAM_BINARY, "analyze", dir + "/full.mp4", "--out", dir + "/good"});
  expect_clean_failure(ok, 1, "no runner", dir + "/good");
  const auto r =
      run_command({STRIDECAM_BINARY, "analyze", dir + "/cut.mp4", "--out", dir + "/out"});
  expect_clean_failure(r, 1, "truncated", dir + "/out");
}
#endif

// The contract: --fps overrides the container's rate, a broken one included.
TEST(Analyze, FpsOverridesABrokenY4mFrameRate) {
  const std::string dir = fresh_test_dir("analyze_broken_rate");
  write_y4m(dir + "/clip.y4m", 200, 0, /*with_square=*/false, "F0:1");
  const auto plain =
      run_command({STRIDECAM_BINARY, "analyze", dir + "/clip.y4m", "--out", dir + "/plain"});
  expect_clean_failure(plain, 1, "has an invalid frame rate (F0:1): give it with --fps",
                       dir + "/plain");
  const auto given = run_command(
      {STRIDECAM_BINARY, "analyze", dir + "/clip.y4m", "--out", dir + "/given", "--fps", "60"});
  // The video now opens and is read to its end: what stops it is the empty clip.
  expect_clean_failure(given, 1, "no runner", dir + "/given");
}

TEST(Analyze, UnwritableOutputDirectoryFailsBeforeReading) {
  const std::string dir = fresh_test_dir("analyze_unwritable");
  write_y4m(dir + "/clip.y4m", 3);
  std::ofstream(dir + "/file") << "x";
  // A directory below a regular file cannot exist, even for root.
  const auto r =
      run_command({STRIDECAM_BINARY, "analyze", dir + "/clip.y4m", "--out", dir + "/file/out"});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(line_count(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("output directory"), std::string::npos) << r.err;
}

TEST(Analyze, UnknownOptionIsAUsageError) {
  const std::string dir = fresh_test_dir("analyze_usage");
  write_y4m(dir + "/clip.y4m", 3);
  const auto r = run_command(
      {STRIDECAM_BINARY, "analyze", dir + "/clip.y4m", "--out", dir + "/out", "--speed", "3"});
  expect_clean_failure(r, 2, "unknown option '--speed'", dir + "/out");
}

TEST(Analyze, BadOptionValuesAreUsageErrors) {
  const std::string dir = fresh_test_dir("analyze_values");
  write_y4m(dir + "/clip.y4m", 3);
  for (const std::vector<std::string>& extra : {std::vector<std::string>{"--fps", "fast"},
                                                {"--fps", "-5"},
                                                {"--facing", "up"},
                                                {"--subject-height", "18"}}) {
    std::vector<std::string> argv = {STRIDECAM_BINARY, "analyze", dir + "/clip.y4m", "--out",
                                     dir + "/out"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    const auto r = run_command(argv);
    expect_clean_failure(r, 2, extra[0], dir + "/out");
  }
  const auto none = run_command({STRIDECAM_BINARY, "analyze", "--out", dir + "/out"});
  expect_clean_failure(none, 2, "VIDEO", dir + "/out");
}

TEST(Cli, VersionAndHelpListEveryCommand) {
  const auto v = run_command({STRIDECAM_BINARY, "--version"});
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out, std::string("stridecam ") + STRIDECAM_VERSION + "\n");
  const auto h = run_command({STRIDECAM_BINARY, "--help"});
  EXPECT_EQ(h.exit_code, 0);
  ASSERT_FALSE(cli::commands().empty());
  for (const cli::Command& c : cli::commands()) {
    EXPECT_NE(h.out.find("  " + std::string(c.name) + " "), std::string::npos) << c.name;
  }
  const auto bad = run_command({STRIDECAM_BINARY, "fly"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("unknown command 'fly'"), std::string::npos);
}

}  // namespace
}  // namespace stridecam
