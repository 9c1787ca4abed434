// report.html's session timeline: frames whose fit quality is low, and
// frames without a tracked runner, are shaded where they lie in time.
#include "app/analyze/report_html.hpp"

#include <gtest/gtest.h>

#include <string>

#include "app/analyze/timeline_plot.hpp"
#include "tests/algo/gait/fukuchi_trial.hpp"
#include "tests/app/analyze/mocap_frames.hpp"

namespace stridecam {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1))
    ++n;
  return n;
}

std::string report_of(const testing::MocapClip& clip) {
  AnalysisScene scene;
  scene.fps = clip.fps;
  auto a = analyze_gait(clip.frames, scene);
  EXPECT_TRUE(a.is_ok()) << a.status().message();
  return a ? format_report_html(a.value(), scene, clip.frames) : std::string{};
}

TEST(ReportHtml, LowFitFramesAreShadedInTheSessionTimeline) {
  if (!testing::fukuchi_available()) GTEST_SKIP() << "no ../shared/data/fukuchi-rbds001";
  auto clip = testing::mocap_clip(1, 8);
  EXPECT_EQ(count(report_of(clip), "class=\"lowfit\""), 0) << "every marker frame fits";
  // Two separate runs of poorly fitted frames: two shaded bands.
  for (std::size_t i = 100; i < 110; ++i)
    clip.frames[i].fit = 0.5F * kLowFit;
  for (std::size_t i = 300; i < 301; ++i)
    clip.frames[i].fit = 0.9F * kLowFit;
  const std::string html = report_of(clip);
  EXPECT_EQ(count(html, "class=\"lowfit\""), 2);
  EXPECT_EQ(count(html, "class=\"untracked\""), 0);
}

TEST(TimelinePlot, ShadesEachRunWhereItLiesAndBreaksTheLinesAtUntrackedFrames) {
  const std::vector<double> right(100, 10.0), left(100, -10.0);
  std::vector<std::uint8_t> tracked(100, 1);
  std::vector<float> fit(100, 0.8F);
  for (int f = 50; f < 60; ++f)
    tracked[f] = 0;
  for (int f = 20; f < 30; ++f)
    fit[f] = 0.3F;
  const std::string svg = timeline_plot_svg("t", {100.0, right, left, tracked, fit, 0.5F});
  EXPECT_EQ(count(svg, "class=\"lowfit\""), 1);
  EXPECT_EQ(count(svg, "class=\"untracked\""), 1);
  // The plot is 990 px wide from x = 48 over 100 frames: the low-fit run at frame 20.
  EXPECT_NE(svg.find("<rect class=\"lowfit\" x=\"246.0\""), std::string::npos) << svg;
  EXPECT_EQ(count(svg, "class=\"mean\""), 4) << "each side's line broken once";
  EXPECT_EQ(count(svg, "class=\"fitline\""), 2);
}

}  // namespace
}  // namespace stridecam
