// Rendering a domain set on demand: generate, encode through ffmpeg, decode
// back to y4m, cache by seed; and the set's contact sheet. Host only (ffmpeg,
// imgcodecs).
#include <cstdlib>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <string>

#include "tests/synth/clip_renderer.hpp"
#include "tests/synth/domain.hpp"
#include "tests/synth/loop.hpp"

namespace stridecam::synth {
namespace {

namespace fs = std::filesystem;

std::string quoted(const fs::path& p) {
  std::string out = "'";
  for (char c : p.string())
    out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

Status run(const std::string& command) {
  if (std::system(command.c_str()) != 0)
    return Status::error(StatusCode::kInternal, "failed: %s", command.c_str());
  return Status::ok();
}

bool seed_matches(const DomainClip& clip, const fs::path& dir) {
  std::ifstream in(dir / "scene.json");
  if (!in || !fs::exists(dir / "summary.json")) return false;
  std::stringstream text;
  text << in.rdbuf();
  const std::string version =
      "\"generator_version\": " + std::to_string(kDomainGeneratorVersion) + ",";
  return text.str().find("\"seed\": " + std::to_string(clip.options.seed) + ",") !=
             std::string::npos &&
         text.str().find(version) != std::string::npos;
}

fs::path packed_video(const fs::path& dir) {
  for (const char* name : {"video.mkv", "video.mp4", "video.avi"})
    if (fs::exists(dir / name)) return dir / name;
  return {};
}

bool is_packed(const fs::path& dir) {
  return !packed_video(dir).empty() && fs::exists(dir / "masks.mkv") &&
         !fs::exists(dir / "video.y4m");
}

const std::string kFfmpeg = "ffmpeg -nostdin -v error -y -threads 1 ";
const std::string kExact = " -fflags +bitexact -flags:v +bitexact -map_metadata -1 ";

// Lossless FFV1 (the pixel format kept), single-threaded: reproducible bytes.
Status to_ffv1(const fs::path& y4m, const fs::path& mkv) {
  STRIDECAM_RETURN_IF_ERROR(
      run(kFfmpeg + "-i " + quoted(y4m) + " -c:v ffv1 -level 3 -threads 1" + kExact + quoted(mkv)));
  std::error_code ec;
  fs::remove(y4m, ec);
  return Status::ok();
}

// Encoded video comes back as limited-range yuv420p, what encode_clip_video() decodes to.
// Decoded beside `y4m` and renamed into place: a benchmark killed while
// unpacking leaves no partial `y4m` for the next one to read as the clip.
Status to_y4m(const fs::path& video, const fs::path& y4m) {
  const bool lossless = video.extension() == ".mkv";
  fs::path partial = y4m;
  partial += ".partial";
  STRIDECAM_RETURN_IF_ERROR(run(kFfmpeg + "-i " + quoted(video) +
                                (lossless ? "" : " -pix_fmt yuv420p") +
                                " -f yuv4mpegpipe -strict -1" + kExact + quoted(partial)));
  std::error_code ec;
  fs::rename(partial, y4m, ec);
  if (ec) return Status::error(StatusCode::kIoError, "cannot rename '%s'", partial.c_str());
  return Status::ok();
}

}  // namespace

Status encode_clip_video(Encoding e, const fs::path& dir, std::vector<std::string>* files) {
  if (e == Encoding::kRaw) return Status::ok();
  const fs::path raw = dir / "video.y4m", decoded = dir / "decoded.y4m";
  const bool h264 = e != Encoding::kMjpeg;
  const fs::path encoded = dir / (h264 ? "video.mp4" : "video.avi");
  const int crf = e == Encoding::kH264Crf18 ? 18 : e == Encoding::kH264Crf23 ? 23 : 28;
  // -threads 1 and bitexact flags: the same input gives the same bytes.
  const std::string common = "ffmpeg -nostdin -v error -y -threads 1 ";
  const std::string exact = " -fflags +bitexact -flags:v +bitexact -map_metadata -1 ";
  std::string codec = h264 ? "-c:v libx264 -preset medium -crf " + std::to_string(crf) +
                                 " -pix_fmt yuv420p -x264-params threads=1"
                           : "-c:v mjpeg -q:v 4 -pix_fmt yuvj420p";
  STRIDECAM_RETURN_IF_ERROR(
      run(common + "-i " + quoted(raw) + " " + codec + exact + quoted(encoded)));
  STRIDECAM_RETURN_IF_ERROR(run(common + "-i " + quoted(encoded) +
                                " -pix_fmt yuv420p -f yuv4mpegpipe" + exact + quoted(decoded)));
  std::error_code ec;
  fs::rename(decoded, raw, ec);
  if (ec) return Status::error(StatusCode::kIoError, "cannot replace '%s'", raw.c_str());
  if (files) files->push_back(encoded.filename().string());
  return Status::ok();
}

Status pack_domain_clip(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir / "video.y4m")) {
    if (fs::exists(dir / "video.mp4") || fs::exists(dir / "video.avi"))
      fs::remove(dir / "video.y4m", ec);  // the decoded copy: made again on use
    else
      STRIDECAM_RETURN_IF_ERROR(to_ffv1(dir / "video.y4m", dir / "video.mkv"));
  }
  for (const char* name : {"masks", "shadows"})
    if (fs::exists(dir / (std::string(name) + ".y4m")))
      STRIDECAM_RETURN_IF_ERROR(
          to_ffv1(dir / (std::string(name) + ".y4m"), dir / (std::string(name) + ".mkv")));
  return Status::ok();
}

Status unpack_domain_clip(const fs::path& dir) {
  const fs::path video = packed_video(dir);
  if (video.empty() || !fs::exists(dir / "masks.mkv"))
    return Status::error(StatusCode::kNotFound, "'%s' holds no packed clip", dir.c_str());
  if (!fs::exists(dir / "video.y4m")) STRIDECAM_RETURN_IF_ERROR(to_y4m(video, dir / "video.y4m"));
  if (!fs::exists(dir / "masks.y4m"))
    STRIDECAM_RETURN_IF_ERROR(to_y4m(dir / "masks.mkv", dir / "masks.y4m"));
  if (fs::exists(dir / "shadows.mkv") && !fs::exists(dir / "shadows.y4m"))
    STRIDECAM_RETURN_IF_ERROR(to_y4m(dir / "shadows.mkv", dir / "shadows.y4m"));
  return Status::ok();
}

void remove_unpacked(const fs::path& dir) {
  std::error_code ec;
  if (!packed_video(dir).empty()) fs::remove(dir / "video.y4m", ec);
  if (fs::exists(dir / "masks.mkv")) fs::remove(dir / "masks.y4m", ec);
  if (fs::exists(dir / "shadows.mkv")) fs::remove(dir / "shadows.y4m", ec);
}

Status ensure_domain_clip(const DomainClip& clip, const fs::path& dir, bool* rendered) {
  if (rendered) *rendered = false;
  if (seed_matches(clip, dir)) {
    if (is_packed(dir)) return Status::ok();
    if (fs::exists(dir / "video.y4m") && fs::exists(dir / "masks.y4m"))
      return pack_domain_clip(dir);  // rendered, not yet packed
  }
  std::error_code ec;
  fs::remove_all(dir, ec);
  STRIDECAM_RETURN_IF_ERROR(generate_clip(clip.options, dir));
  // summary.json last: a clip interrupted while encoding is rendered again.
  fs::rename(dir / "summary.json", dir / "summary.partial", ec);
  STRIDECAM_RETURN_IF_ERROR(encode_clip_video(clip.options.look.encoding, dir, nullptr));
  STRIDECAM_RETURN_IF_ERROR(pack_domain_clip(dir));
  fs::rename(dir / "summary.partial", dir / "summary.json", ec);
  if (ec) return Status::error(StatusCode::kIoError, "cannot finish '%s'", dir.c_str());
  if (rendered) *rendered = true;
  return Status::ok();
}

Status write_set_contact_sheet(const std::vector<DomainClip>& set, const fs::path& png) {
  constexpr int kTileW = 400, kTileH = 250, kColumns = 4;
  const int rows = (static_cast<int>(set.size()) + kColumns - 1) / kColumns;
  cv::Mat sheet(rows * kTileH, kColumns * kTileW, CV_8UC3, cv::Scalar(32, 32, 32));
  try {
    for (std::size_t k = 0; k < set.size(); ++k) {
      const ClipOptions& o = set[k].options;
      Motion motion;
      STRIDECAM_RETURN_IF_ERROR(load_prepared_motion(o, &motion));
      MotionLoop loop;
      STRIDECAM_RETURN_IF_ERROR(loop.configure(&motion));
      ClipRenderer r;
      STRIDECAM_RETURN_IF_ERROR(r.configure(o, &motion, &loop));
      FrameTruth truth;
      r.render(r.empty_frames() + (r.frame_count() - r.empty_frames()) / 2, &truth);
      const double s = std::min(static_cast<double>(kTileW - 4) / o.width,
                                static_cast<double>(kTileH - 34) / o.height);
      cv::Mat tile;
      cv::resize(r.frame(), tile, cv::Size(), s, s, cv::INTER_AREA);
      const int x = static_cast<int>(k % kColumns) * kTileW,
                y = static_cast<int>(k / kColumns) * kTileH;
      tile.copyTo(sheet(cv::Rect(x, y, tile.cols, tile.rows)));
      char label[160];
      std::snprintf(label, sizeof label, "%s %s %dx%d@%.0f", set[k].name.c_str(),
                    trial_name(set[k].trial), o.width, o.height, o.fps);
      cv::putText(sheet, label, cv::Point(x + 4, y + kTileH - 16), cv::FONT_HERSHEY_SIMPLEX, 0.34,
                  cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
      std::snprintf(label, sizeof label, "%s %s %s", encoding_name(o.look.encoding),
                    o.look.scene_kind.c_str(), o.look.body_kind.c_str());
      cv::putText(sheet, label, cv::Point(x + 4, y + kTileH - 4), cv::FONT_HERSHEY_SIMPLEX, 0.34,
                  cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
    }
    if (!cv::imwrite(png.string(), sheet))
      return Status::error(StatusCode::kIoError, "cannot write '%s'", png.c_str());
  } catch (const cv::Exception& e) {
    return Status::error(StatusCode::kInternal, "OpenCV failed: %s", e.what());
  }
  return Status::ok();
}

}  // namespace stridecam::synth
