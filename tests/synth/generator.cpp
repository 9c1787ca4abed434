// generate_clip(): motion -> loop -> renderer -> video, masks and truth files.
#include "tests/synth/generator.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <memory>
#if defined(STRIDECAM_OFFLINE_TOOLS)
#include <opencv2/videoio.hpp>
#endif

#include "app/contract/angles_csv.hpp"
#include "tests/synth/clip_renderer.hpp"
#include "tests/synth/domain.hpp"
#include "tests/synth/truth_files.hpp"
#include "tests/synth/y4m_writer.hpp"

#ifndef STRIDECAM_SHARED_DIR
#define STRIDECAM_SHARED_DIR "../shared"
#endif

namespace stridecam::synth {

std::filesystem::path default_data_dir() {
  if (const char* env = std::getenv("STRIDECAM_DATA_DIR"); env && *env) return env;
  return std::filesystem::path(STRIDECAM_SHARED_DIR) / "data" / "fukuchi-rbds001";
}

Status validate_options(const ClipOptions& o) {
  if (o.width < 320 || o.width > 1920 || o.height < 240 || o.height > 1080 || o.width % 2 ||
      o.height % 2)
    return Status::error(StatusCode::kInvalidArgument,
                         "size %dx%d is outside 320x240..1920x1080 or not even", o.width, o.height);
  if (o.fps < 60.0 || o.fps > 240.0)
    return Status::error(StatusCode::kInvalidArgument, "fps %.3f is outside 60..240", o.fps);
  if (!(o.seconds > 0.0) || o.seconds > 7200.0)
    return Status::error(StatusCode::kInvalidArgument, "seconds %.3f is outside (0, 7200]",
                         o.seconds);
  if (o.empty_s < 0.0 || o.noise_sigma < 0.0 || o.drift_amplitude < 0.0 ||
      o.drift_amplitude > 0.5 || o.drift_period_s <= 0.0 || o.runner_scale < 0.2 ||
      o.runner_scale > 0.9)
    return Status::error(StatusCode::kInvalidArgument, "a realism option is out of range");
  if (o.k1 < -0.5 || o.k1 > 0.5 || o.k2 < -0.3 || o.k2 > 0.3)
    return Status::error(StatusCode::kInvalidArgument, "distortion k1/k2 out of range");
  return Status::ok();
}

Status load_prepared_motion(const ClipOptions& o, Motion* m) {
  const std::filesystem::path src =
      o.motion.empty() ? (o.data_dir.empty() ? default_data_dir() : o.data_dir) : o.motion;
  std::error_code ec;
  if (o.motion.empty() && !std::filesystem::exists(src / "RBDS001runT35_markers.csv", ec))
    return Status::error(StatusCode::kNotFound,
                         "the Fukuchi trial is not in '%s' (set --data DIR or STRIDECAM_DATA_DIR)",
                         src.c_str());
  STRIDECAM_RETURN_IF_ERROR(load_motion(src, m));
  STRIDECAM_RETURN_IF_ERROR(prepare_motion(m));
  if (o.look.enabled) apply_body_shape(o.look, m);
  return Status::ok();
}

namespace {

void print_point(std::FILE* f, const cv::Point2d& p) {
  std::fprintf(f, ",%.3f,%.3f", p.x, p.y);
}

}  // namespace

Status export_motion_csv(const ClipOptions& o, const std::filesystem::path& csv) {
  Motion m;
  STRIDECAM_RETURN_IF_ERROR(load_prepared_motion(o, &m));
  return save_motion_csv(m, csv);
}

Status generate_clip(const ClipOptions& o, const std::filesystem::path& dir, ClipReport* report) {
  const auto start = std::chrono::steady_clock::now();
  STRIDECAM_RETURN_IF_ERROR(validate_options(o));
  Motion motion;
  STRIDECAM_RETURN_IF_ERROR(load_prepared_motion(o, &motion));
  MotionLoop loop;
  STRIDECAM_RETURN_IF_ERROR(loop.configure(&motion));
  const double belt = o.belt_speed_mps > 0 ? o.belt_speed_mps : motion.belt_speed_mps;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return Status::error(StatusCode::kIoError, "cannot create '%s'", dir.c_str());
  // No stale summary may make a half-written directory look complete.
  std::filesystem::remove(dir / "summary.json", ec);
  try {
    ClipRenderer renderer;
    STRIDECAM_RETURN_IF_ERROR(renderer.configure(o, &motion, &loop));
    std::vector<std::string> files;
#if defined(STRIDECAM_OFFLINE_TOOLS)
    cv::VideoWriter mp4;
#else
    // The board's OpenCV has no videoio: y4m only (what the device tests replay).
    struct {
      bool isOpened() const { return false; }
      void write(const cv::Mat&) {}
      void release() {}
    } mp4;
    if (o.format != VideoFormat::kY4m)
      return Status::error(StatusCode::kUnavailable, "this build writes y4m clips only");
#endif
    Y4mWriter y4m, masks, shadows;
#if defined(STRIDECAM_OFFLINE_TOOLS)
    if (o.format != VideoFormat::kY4m) {
      mp4.open((dir / "video.mp4").string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'), o.fps,
               cv::Size(o.width, o.height), true);
      if (!mp4.isOpened())
        return Status::error(StatusCode::kUnavailable, "OpenCV cannot write mp4v video '%s'",
                             (dir / "video.mp4").c_str());
      files.push_back("video.mp4");
    }
#endif
    if (o.format != VideoFormat::kMp4) {
      STRIDECAM_RETURN_IF_ERROR(y4m.open(dir / "video.y4m", o.width, o.height, o.fps, false));
      files.push_back("video.y4m");
    }
    if (o.write_masks) {
      STRIDECAM_RETURN_IF_ERROR(masks.open(dir / "masks.y4m", o.width, o.height, o.fps, true));
      files.push_back("masks.y4m");
    }
    const bool write_shadows = o.write_masks && o.look.enabled;
    if (write_shadows) {
      STRIDECAM_RETURN_IF_ERROR(shadows.open(dir / "shadows.y4m", o.width, o.height, o.fps, true));
      files.push_back("shadows.y4m");
    }
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> angles(
        std::fopen((dir / "angles.csv").c_str(), "w"), &std::fclose);
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> joints(
        std::fopen((dir / "joints.csv").c_str(), "w"), &std::fclose);
    if (!angles || !joints)
      return Status::error(StatusCode::kIoError, "cannot write into '%s'", dir.c_str());
    std::fwrite(contract::kAnglesOnlyCsvHeader.data(), 1, contract::kAnglesOnlyCsvHeader.size(),
                angles.get());
    std::fprintf(joints.get(), "frame,time_s,valid,neck_x,neck_y,hip_x,hip_y");
    const Point order[] = {kRHip,      kRKnee,  kRAnkle, kRHeel,     kRToe,        kLHip,
                           kLKnee,     kLAnkle, kLHeel,  kLToe,      kLumbosacral, kHead,
                           kRShoulder, kRElbow, kRWrist, kLShoulder, kLElbow,      kLWrist};
    for (Point p : order)
      std::fprintf(joints.get(), ",%s_x,%s_y", point_name(p), point_name(p));
    std::fprintf(joints.get(), "\n");
    const SceneGeometry& g = renderer.geometry();
    const Side far = o.facing == Facing::kRight ? kLeft : kRight;
    const auto is_far = [far](Point q) {
      return (q >= leg_point(far, kHipOff) && q <= leg_point(far, kToeOff)) ||
             (far == kRight ? (q >= kRShoulder && q <= kRWrist)
                            : (q >= kLShoulder && q <= kLWrist));
    };
    FrameTruth truth;
    int valid = 0;
    for (int i = 0; i < renderer.frame_count(); ++i) {
      renderer.render(i, &truth);
      if (mp4.isOpened()) mp4.write(renderer.frame());
      if (o.format != VideoFormat::kMp4) STRIDECAM_RETURN_IF_ERROR(y4m.write(renderer.frame()));
      if (o.write_masks) STRIDECAM_RETURN_IF_ERROR(masks.write(renderer.mask()));
      if (write_shadows) STRIDECAM_RETURN_IF_ERROR(shadows.write(renderer.shadow_mask()));
      const double t = i / o.fps;
      std::fprintf(angles.get(), "%d,%.6f,%d", i, t, truth.valid ? 1 : 0);
      std::fprintf(joints.get(), "%d,%.6f,%d", i, t, truth.valid ? 1 : 0);
      if (truth.valid) {
        ++valid;
        for (double a : truth.angles)
          std::fprintf(angles.get(), ",%.4f", a);
        const PointSet& p = truth.pose;
        print_point(joints.get(), g.to_image(p[kNeck]));
        print_point(joints.get(), g.to_image(0.5 * (p[kRHip] + p[kLHip])));
        for (Point q : order)
          print_point(joints.get(), is_far(q) ? g.to_image_far(p[q]) : g.to_image(p[q]));
      } else {
        for (int k = 0; k < kNumAngles; ++k)
          std::fputc(',', angles.get());
        for (std::size_t k = 0; k < 2 * (std::size(order) + 2); ++k)
          std::fputc(',', joints.get());
      }
      std::fputc('\n', angles.get());
      std::fputc('\n', joints.get());
    }
    mp4.release();
    STRIDECAM_RETURN_IF_ERROR(y4m.close());
    STRIDECAM_RETURN_IF_ERROR(masks.close());
    STRIDECAM_RETURN_IF_ERROR(shadows.close());
    if (std::fclose(angles.release()) != 0 || std::fclose(joints.release()) != 0)
      return Status::error(StatusCode::kIoError, "cannot finish the CSV files in '%s'",
                           dir.c_str());
    // Truth events: the source's (force-plate) events carried through the loop.
    std::vector<GaitEvent> events;
    if (renderer.empty_frames() < renderer.frame_count()) {
      const double from = renderer.loop_time(renderer.empty_frames());
      const double to = renderer.loop_time(renderer.frame_count() - 1) + 1e-9;
      for (GaitEvent e : loop.events_between(from, to)) {
        e.time_s = e.time_s + o.empty_s - o.phase_offset_s;
        events.push_back(e);
      }
    }
    STRIDECAM_RETURN_IF_ERROR(write_events_csv(dir / "events.csv", events, o.fps));
    files.insert(files.end(),
                 {"angles.csv", "events.csv", "joints.csv", "scene.json", "summary.json"});
    STRIDECAM_RETURN_IF_ERROR(
        write_scene_json(dir / "scene.json", o, renderer, motion, loop, belt, files));
    ClipCounts counts{o.fps, renderer.frame_count(), valid, belt};
    STRIDECAM_RETURN_IF_ERROR(write_summary_json(dir / "summary.json", counts, events));
    if (report) {
      report->frames = renderer.frame_count();
      report->valid_frames = valid;
      report->events = static_cast<int>(events.size());
      report->belt_speed_mps = belt;
      report->render_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  } catch (const cv::Exception& e) {
    return Status::error(StatusCode::kInternal, "OpenCV failed while rendering: %s", e.what());
  }
  return Status::ok();
}

}  // namespace stridecam::synth
