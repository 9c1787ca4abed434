// stridecam-segment-masks: our segmenter over a y4m clip, printing a digest of
// every silhouette, so two builds (host and arm64 under qemu) can be held
// equal mask for mask. No OpenCV: it builds for the board's target too.
// With --track the tracker (default configuration, seed 1) poses every
// silhouette as well, and each frame's pose, angles, fit and validity join
// a second digest: the tracker held equal across builds too.
//
//   stridecam-segment-masks VIDEO.y4m [--frames N] [--track]
//   -> one line per tracked frame "frame digest area", then "total digest frames";
//      with --track also "pose frame rotations... | thighs feet fit" per valid
//      frame (to find the first that differs), "poses digest valid_frames" and
//      "labels digest frames_chain_1_near" (the whole-clip leg labelling's answer)
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "algo/segment/segmenter.hpp"
#include "algo/track/leg_labelling.hpp"
#include "algo/track/tracker.hpp"
#include "drivers/camera/y4m_file_source.hpp"

namespace {

// FNV-1a over bytes.
std::uint64_t fnv1a(std::uint64_t h, const std::uint8_t* p, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    h = (h ^ p[i]) * 1099511628211ULL;
  return h;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fputs("usage: stridecam-segment-masks VIDEO.y4m [--frames N]\n", stderr);
    return 2;
  }
  long limit = -1;
  bool track = false;
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--frames") == 0 && i + 1 < argc) {
      limit = std::atol(argv[++i]);
    } else if (std::strcmp(argv[i], "--track") == 0) {
      track = true;
    } else {
      std::fprintf(stderr, "stridecam-segment-masks: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  auto opened = stridecam::Y4mFileSource::open(argv[1]);
  if (!opened) {
    std::fprintf(stderr, "stridecam-segment-masks: %.*s\n",
                 static_cast<int>(opened.status().message().size()),
                 opened.status().message().data());
    return 1;
  }
  stridecam::Y4mFileSource& source = *opened.value();
  stridecam::SegmenterConfig config;
  config.frame_rate_hz = static_cast<float>(source.info().fps);
  config.learning_s = 1.5F;  // the generator's clips start with 2 s of empty treadmill
  stridecam::Segmenter segmenter;
  if (!segmenter.configure(config, source.info().width, source.info().height)) return 1;
  stridecam::Tracker tracker;
  bool tracker_configured = false;
  std::uint64_t poses = 1469598103934665603ULL;
  long valid_frames = 0;
  std::vector<stridecam::LegLabelFrame> leg_frames;  // the whole-clip leg labelling's input
  std::uint64_t total = 1469598103934665603ULL;
  long frames = 0;
  stridecam::Frame frame;
  while ((limit < 0 || frames < limit) && source.next(frame).is_ok()) {
    auto r = segmenter.process(frame.yuv());
    if (!r) {
      std::fprintf(stderr, "stridecam-segment-masks: %.*s\n",
                   static_cast<int>(r.status().message().size()), r.status().message().data());
      return 1;
    }
    ++frames;
    if (r->phase != stridecam::SegmentationPhase::kTracking) continue;
    std::uint64_t h = 1469598103934665603ULL;
    const stridecam::ConstGrayView s = r->silhouette;
    for (int y = 0; y < s.height; ++y)
      h = fnv1a(h, s.row(y), static_cast<std::size_t>(s.width));
    total = fnv1a(total, reinterpret_cast<const std::uint8_t*>(&h), sizeof h);
    std::printf("%lld %016llx %d\n", static_cast<long long>(r->frame_index),
                static_cast<unsigned long long>(h), r->runner_area_px);
    if (!track) continue;
    if (!tracker_configured) {
      stridecam::TrackerConfig tc;
      tc.width_px = s.width;
      tc.height_px = s.height;
      tc.fps = static_cast<float>(source.info().fps);
      if (!tracker.configure(tc)) return 1;
      tracker_configured = true;
    }
    auto e = tracker.track({r->silhouette, r->luma, r->silhouette_bits});
    if (!e) return 1;
    const auto add = [&](const void* p, std::size_t n) {
      poses = fnv1a(poses, static_cast<const std::uint8_t*>(p), n);
    };
    leg_frames.push_back(stridecam::leg_label_frame_of(*e));
    const std::uint8_t valid = e->valid ? 1 : 0;
    add(&valid, 1);
    valid_frames += valid;
    if (!e->valid) continue;
    add(e->pose.rotation_rad.data(), sizeof(float) * e->pose.rotation_rad.size());
    add(&e->pose.tx_px, sizeof(float));
    add(&e->pose.ty_px, sizeof(float));
    add(&e->fit, sizeof(float));
    add(&e->angles, sizeof(e->angles));
    std::printf("pose %lld", static_cast<long long>(r->frame_index));
    for (const float v : e->pose.rotation_rad)
      std::printf(" %.9g", v);
    std::printf(" | %.9g %.9g %.9g %.9g %.9g\n", e->angles.thigh_deg[0], e->angles.thigh_deg[1],
                e->angles.foot_deg[0], e->angles.foot_deg[1], e->fit);
  }
  std::printf("total %016llx %ld\n", static_cast<unsigned long long>(total), frames);
  if (track) {
    std::printf("poses %016llx %ld\n", static_cast<unsigned long long>(poses), valid_frames);
    std::vector<std::uint8_t> near(leg_frames.size());
    if (!stridecam::label_near_chains(leg_frames, {}, near)) return 1;
    std::uint64_t labels = 1469598103934665603ULL;
    labels = fnv1a(labels, near.data(), near.size());
    long chain_one = 0;
    for (const std::uint8_t n : near)
      chain_one += n;
    std::printf("labels %016llx %ld\n", static_cast<unsigned long long>(labels), chain_one);
  }
  return 0;
}
