// The option parser's refusals, and the sub-commands that use it refusing a
// bad number with exit status 2 and one sentence naming the option and unit.
#include "app/cli/option_parser.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/cli/exit_codes.hpp"
#include "tests/support/run_command.hpp"

namespace stridecam::cli {
namespace {

using stridecam::testing::run_command;

std::string refusal(const Result<double>& r) {
  EXPECT_FALSE(r.is_ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  return std::string(r.status().message());
}

TEST(ParseNumber, AcceptsDecimalNumbersWithinTheBounds) {
  EXPECT_EQ(parse_number("fps", "60", 1, 2000, "frames per second").value(), 60.0);
  EXPECT_EQ(parse_number("fps", "29.97", 1, 2000, "frames per second").value(), 29.97);
  EXPECT_EQ(parse_number("fps", ".5e2", 1, 2000, "frames per second").value(), 50.0);
  EXPECT_EQ(parse_number("idle-exit", "0", 0, 60, "seconds").value(), 0.0);
  EXPECT_EQ(parse_number("idle-exit", "+2.", 0, 60, "seconds").value(), 2.0);
}

TEST(ParseNumber, RefusesWhatIsNotADecimalNumberNamingTheOptionAndUnit) {
  for (const char* text : {"abc", "nan", "inf", "-inf", "0x3c", "0x1p4", " 60", "60 ", "6O", "",
                           "1e", ".", "+", "1,5", "1e999"}) {
    EXPECT_EQ(refusal(parse_number("fps", text, 1, 2000, "frames per second")),
              "option '--fps' needs a decimal number of frames per second, not '" +
                  std::string(text) + "'")
        << text;
  }
}

TEST(ParseNumber, RefusesANumberOutsideTheBounds) {
  EXPECT_EQ(refusal(parse_number("idle-exit", "-1", 0, 86400, "seconds")),
            "option '--idle-exit' must be between 0 and 86400 seconds, not -1");
  EXPECT_EQ(refusal(parse_number("subject-height", "2.7", 0.8, 2.6, "metres")),
            "option '--subject-height' must be between 0.8 and 2.6 metres, not 2.7");
}

TEST(ParseInteger, AcceptsWholeNumbersAndRefusesTheRest) {
  EXPECT_EQ(parse_integer("baud", "115200", 1, 4'000'000, "bits per second").value(), 115200);
  for (const char* text : {"9600.0", "1e4", "0x2580", "abc", "", "-", " 9600"}) {
    auto r = parse_integer("baud", text, 1, 4'000'000, "bits per second");
    ASSERT_FALSE(r.is_ok()) << text;
    EXPECT_EQ(
        r.status().message(),
        "option '--baud' needs a whole number of bits per second, not '" + std::string(text) + "'");
  }
  auto big = parse_integer("baud", "99999999999999999999", 1, 4'000'000, "bits per second");
  ASSERT_FALSE(big.is_ok());
  EXPECT_EQ(big.status().message(),
            "option '--baud' must be between 1 and 4000000 bits per second, not "
            "99999999999999999999");
}

TEST(ParseOptions, RefusesUnknownRepeatedAndIncompleteOptions) {
  const std::vector<OptionSpec> specs = {{"fps", true}, {"fast", false}};
  auto run = [&](std::vector<std::string> args) {
    std::vector<char*> argv;
    for (std::string& a : args)
      argv.push_back(a.data());
    return parse_options(static_cast<int>(argv.size()), argv.data(), specs);
  };
  EXPECT_EQ(run({"decode", "--speed", "3"}).status().message(),
            "unknown option '--speed' (see 'stridecam decode --help')");
  EXPECT_EQ(run({"decode", "-x"}).status().message(),
            "unknown option '-x' (see 'stridecam decode --help')");
  EXPECT_EQ(run({"decode", "--fps"}).status().message(), "option '--fps' needs a value");
  EXPECT_EQ(run({"decode", "--fast=1"}).status().message(), "option '--fast' takes no value");
  EXPECT_EQ(run({"decode", "--fps", "1", "--fps=2"}).status().message(),
            "option '--fps' is given twice");
  auto ok = run({"decode", "-", "--fps=30", "--fast", "--", "--fps"});
  ASSERT_TRUE(ok.is_ok()) << ok.status().message();
  EXPECT_EQ(*ok->get("fps"), "30");
  EXPECT_TRUE(ok->has("fast"));
  EXPECT_EQ(ok->positional, (std::vector<std::string>{"-", "--fps"}));
}

// The first line on stderr (decode adds its usage on a second line).
std::string first_line(const std::string& err) {
  return err.substr(0, err.find('\n'));
}

TEST(CommandRefusals, DecodeRefusesABadIdleExitOrBaud) {
  const struct {
    std::vector<std::string> args;
    std::string message;
  } cases[] = {
      {{"--idle-exit", "abc"}, "option '--idle-exit' needs a decimal number of seconds, not 'abc'"},
      {{"--idle-exit", "nan"}, "option '--idle-exit' needs a decimal number of seconds, not 'nan'"},
      {{"--idle-exit", "-1"}, "option '--idle-exit' must be between 0 and 86400 seconds, not -1"},
      {{"--idle-exit=0x10"}, "option '--idle-exit' needs a decimal number of seconds, not '0x10'"},
      {{"--baud", "9600x"}, "option '--baud' needs a whole number of bits per second, not '9600x'"},
      {{"--baud", "1234"}, "--baud must be one of 9600 ... 921600 (a standard rate)"},
      {{"--speed", "3"}, "unknown option '--speed' (see 'stridecam decode --help')"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> argv = {STRIDECAM_BINARY, "decode", "-"};
    argv.insert(argv.end(), c.args.begin(), c.args.end());
    const auto r = run_command(argv);
    EXPECT_EQ(r.exit_code, kExitUsage) << c.message;
    EXPECT_EQ(first_line(r.err), "stridecam decode: " + c.message);
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST(CommandRefusals, AnalyzeRefusesAHexOrEndlessFps) {
  for (const char* fps : {"0x3c", "inf", "60fps"}) {
    const auto r = run_command({STRIDECAM_BINARY, "analyze", "clip.y4m", "--out",
                                STRIDECAM_TEST_TMP_DIR "/never", "--fps", fps});
    EXPECT_EQ(r.exit_code, kExitUsage) << fps;
    EXPECT_EQ(r.err,
              "stridecam analyze: option '--fps' needs a decimal number of frames per "
              "second, not '" +
                  std::string(fps) + "'\n");
  }
}

TEST(CommandRefusals, CalibrateRefusesABadSquareSize) {
  const auto r =
      run_command({STRIDECAM_BINARY, "calibrate", "a.png", "--square", "25mm", "--out", "cam.txt"});
  EXPECT_EQ(r.exit_code, kExitUsage);
  EXPECT_EQ(r.err,
            "stridecam calibrate: option '--square' needs a decimal number of millimetres, not "
            "'25mm'\n");
}

TEST(CommandRefusals, RunRefusesUnknownOptionsAndArguments) {
  auto r = run_command({STRIDECAM_BINARY, "run", "--frobnicate"});
  EXPECT_EQ(r.exit_code, kExitUsage);
  EXPECT_EQ(r.err,
            "stridecam run: unknown option '--frobnicate' (see 'stridecam run --help'); usage: "
            "stridecam run [--config FILE]\n");
  r = run_command({STRIDECAM_BINARY, "run", "extra"});
  EXPECT_EQ(r.exit_code, kExitUsage);
  EXPECT_EQ(r.err,
            "stridecam run: unexpected argument 'extra' (usage: stridecam run [--config FILE])\n");
  r = run_command({STRIDECAM_BINARY, "run", "--config"});
  EXPECT_EQ(r.exit_code, kExitUsage);
  EXPECT_EQ(r.err,
            "stridecam run: option '--config' needs a value; usage: stridecam run [--config "
            "FILE]\n");
}

}  // namespace
}  // namespace stridecam::cli
