#include "drivers/camera/libcamera_source.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

#include <libcamera/camera.h>
#include <libcamera/camera_manager.h>
#include <libcamera/control_ids.h>
#include <libcamera/formats.h>
#include <libcamera/framebuffer_allocator.h>
#include <libcamera/request.h>
#include <libcamera/stream.h>
#include <libcamera/version.h>

#include "drivers/camera/yuv420_layout.hpp"

namespace stridecam {

namespace lc = libcamera;

struct LibcameraSource::Impl {
  CameraSettings settings;
  VideoInfo info;
  std::unique_ptr<lc::CameraManager> manager;
  std::shared_ptr<lc::Camera> camera;
  std::unique_ptr<lc::CameraConfiguration> config;
  lc::Stream* stream = nullptr;
  std::unique_ptr<lc::FrameBufferAllocator> allocator;
  std::vector<std::unique_ptr<lc::Request>> requests;
  // Where each buffer's planes are mapped; u and v null when it holds no chroma.
  struct MappedPlanes {
    const std::uint8_t* y = nullptr;
    const std::uint8_t* u = nullptr;
    const std::uint8_t* v = nullptr;
    std::size_t chroma_stride = 0;
  };
  std::map<const lc::FrameBuffer*, MappedPlanes> planes_of;
  std::vector<std::pair<void*, std::size_t>> mappings;
  bool acquired = false;
  bool started = false;

  // Completed requests, handed from libcamera's thread to next(). Capacity is
  // the request count, reserved at open: pushing never allocates.
  std::mutex mutex;
  std::condition_variable completed_cv;
  std::vector<lc::Request*> completed;
  bool disconnected = false;

  lc::Request* held = nullptr;  // the frame the caller is reading
  bool have_sequence = false;
  unsigned last_sequence = 0;
  std::uint64_t dropped = 0;

  // Latest auto-exposure results, and the lock to apply on the next request.
  std::int32_t exposure_us = 0;
  float gain = 0, colour_gains[2] = {0, 0};
  bool lock_pending = false;

  void on_request_completed(lc::Request* request) {
    std::lock_guard<std::mutex> lock(mutex);
    completed.push_back(request);
    completed_cv.notify_one();
  }
  void on_disconnected() {
    std::lock_guard<std::mutex> lock(mutex);
    disconnected = true;
    completed_cv.notify_one();
  }

  Status requeue(lc::Request* request) {
    request->reuse(lc::Request::ReuseBuffers);
    if (lock_pending && exposure_us > 0) {
      lc::ControlList& c = request->controls();
      c.set(lc::controls::AeEnable, false);
      c.set(lc::controls::ExposureTime, exposure_us);
      c.set(lc::controls::AnalogueGain, gain);
      if (colour_gains[0] > 0) {
        c.set(lc::controls::AwbEnable, false);
        c.set(lc::controls::ColourGains, lc::Span<const float, 2>(colour_gains));
      }
      lock_pending = false;
    }
    if (camera->queueRequest(request) != 0) {
      return Status::error(StatusCode::kUnavailable, "the camera refused a frame request");
    }
    return Status::ok();
  }

  // Every fd of a buffer mapped once; the planes located within them.
  Status map_buffers() {
    const std::size_t luma_stride = config->at(0).stride;
    for (const auto& buffer : allocator->buffers(stream)) {
      std::vector<BufferPlane> planes;
      for (const auto& p : buffer->planes())
        planes.push_back({p.fd.get(), p.offset, p.length});
      std::vector<std::pair<int, const std::uint8_t*>> bases;  // fd, its mapping
      for (const BufferPlane& p : planes) {
        if (std::any_of(bases.begin(), bases.end(), [&](const auto& b) { return b.first == p.fd; }))
          continue;
        const std::size_t length = mapped_length(planes, p.fd);
        void* base = ::mmap(nullptr, length, PROT_READ, MAP_SHARED, p.fd, 0);
        if (base == MAP_FAILED) {
          return Status::error(StatusCode::kUnavailable, "cannot map a camera buffer: %s",
                               std::strerror(errno));
        }
        mappings.emplace_back(base, length);
        bases.emplace_back(p.fd, static_cast<const std::uint8_t*>(base));
      }
      auto address = [&](const Yuv420Planes::Place& place) -> const std::uint8_t* {
        for (const auto& [fd, base] : bases) {
          if (fd == place.fd) return base + place.offset;
        }
        return nullptr;
      };
      const Yuv420Planes where = locate_yuv420_planes(planes, info.width, info.height, luma_stride);
      MappedPlanes& mapped = planes_of[buffer.get()];
      mapped.y = address(where.y);
      if (where.has_chroma) {
        mapped.u = address(where.u);
        mapped.v = address(where.v);
        mapped.chroma_stride = where.chroma_stride;
      }
    }
    return Status::ok();
  }

  ~Impl() {
    if (started) camera->stop();
    requests.clear();
    allocator.reset();
    for (auto& [base, length] : mappings)
      ::munmap(base, length);
    if (camera) {
      camera->requestCompleted.disconnect(this);
      camera->disconnected.disconnect(this);
      if (acquired) camera->release();
      camera.reset();
    }
    if (manager) manager->stop();
  }
};

namespace {

Status configure_streams(LibcameraSource::Impl& d) {
  const CameraSettings& s = d.settings;
  const bool select_sensor_mode = s.sensor_width > 0 && s.sensor_height > 0;
  std::vector<lc::StreamRole> roles = {lc::StreamRole::Viewfinder};
#if LIBCAMERA_VERSION_MAJOR == 0 && LIBCAMERA_VERSION_MINOR < 2
  // Before libcamera 0.2 a sensor mode is chosen by asking for a raw stream of its size.
  if (select_sensor_mode) roles.push_back(lc::StreamRole::Raw);
#endif
  d.config = d.camera->generateConfiguration(roles);
  if (!d.config || d.config->size() != roles.size()) {
    return Status::error(StatusCode::kUnavailable, "camera %s cannot produce a YUV stream",
                         d.camera->id().c_str());
  }
  lc::StreamConfiguration& yuv = d.config->at(0);
  yuv.pixelFormat = lc::formats::YUV420;
  yuv.size = {static_cast<unsigned>(s.width), static_cast<unsigned>(s.height)};
  yuv.bufferCount = static_cast<unsigned>(s.buffer_count);
  if (select_sensor_mode) {
#if LIBCAMERA_VERSION_MAJOR == 0 && LIBCAMERA_VERSION_MINOR < 2
    d.config->at(1).size = {static_cast<unsigned>(s.sensor_width),
                            static_cast<unsigned>(s.sensor_height)};
#else
    lc::SensorConfiguration sensor;
    sensor.outputSize = {static_cast<unsigned>(s.sensor_width),
                         static_cast<unsigned>(s.sensor_height)};
    sensor.bitDepth = 10;
    d.config->sensorConfig = sensor;
#endif
  }
  if (d.config->validate() == lc::CameraConfiguration::Invalid) {
    return Status::error(StatusCode::kInvalidArgument, "camera %s cannot stream %dx%d YUV420",
                         d.camera->id().c_str(), s.width, s.height);
  }
  if (yuv.pixelFormat != lc::formats::YUV420) {
    return Status::error(StatusCode::kInvalidArgument, "camera %s offers no YUV420 stream",
                         d.camera->id().c_str());
  }
  if (d.camera->configure(d.config.get()) != 0) {
    return Status::error(StatusCode::kUnavailable, "camera %s refused its configuration",
                         d.camera->id().c_str());
  }
  d.stream = yuv.stream();
  d.info.width = static_cast<int>(yuv.size.width);  // validate() may have adjusted it
  d.info.height = static_cast<int>(yuv.size.height);
  d.info.fps = s.fps;
  d.info.frame_count = -1;
  return Status::ok();
}

Status allocate_requests(LibcameraSource::Impl& d) {
  d.allocator = std::make_unique<lc::FrameBufferAllocator>(d.camera);
  if (d.allocator->allocate(d.stream) < 0) {
    return Status::error(StatusCode::kResourceExhausted, "cannot allocate camera buffers");
  }
  STRIDECAM_RETURN_IF_ERROR(d.map_buffers());
  for (const auto& buffer : d.allocator->buffers(d.stream)) {
    std::unique_ptr<lc::Request> request = d.camera->createRequest();
    if (!request || request->addBuffer(d.stream, buffer.get()) != 0) {
      return Status::error(StatusCode::kResourceExhausted, "cannot create camera requests");
    }
    d.requests.push_back(std::move(request));
  }
  d.completed.reserve(d.requests.size());
  return Status::ok();
}

}  // namespace

LibcameraSource::LibcameraSource(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
LibcameraSource::~LibcameraSource() = default;

Result<std::unique_ptr<LibcameraSource>> LibcameraSource::open(const CameraSettings& settings) {
  if (settings.width <= 0 || settings.height <= 0 || settings.fps <= 0 ||
      settings.buffer_count < 2) {
    return Status::error(StatusCode::kInvalidArgument, "invalid camera settings");
  }
  ::setenv("LIBCAMERA_LOG_LEVELS", "*:ERROR", 0);
  auto d = std::make_unique<Impl>();
  d->settings = settings;
  d->manager = std::make_unique<lc::CameraManager>();
  if (const int ret = d->manager->start(); ret != 0) {
    d->manager.reset();
    return Status::error(StatusCode::kUnavailable, "libcamera could not start: %s",
                         std::strerror(-ret));
  }
  const auto cameras = d->manager->cameras();
  if (cameras.empty()) {
    return Status::error(StatusCode::kNotFound,
                         "no camera found: check the camera cable and that the camera is enabled");
  }
  d->camera = settings.camera_id.empty() ? cameras.front() : d->manager->get(settings.camera_id);
  if (!d->camera) {
    return Status::error(StatusCode::kNotFound, "camera '%s' not found",
                         settings.camera_id.c_str());
  }
  if (d->camera->acquire() != 0) {
    return Status::error(StatusCode::kUnavailable, "camera %s is in use by another program",
                         d->camera->id().c_str());
  }
  d->acquired = true;
  STRIDECAM_RETURN_IF_ERROR(configure_streams(*d));
  STRIDECAM_RETURN_IF_ERROR(allocate_requests(*d));
  d->camera->requestCompleted.connect(d.get(), &Impl::on_request_completed);
  d->camera->disconnected.connect(d.get(), &Impl::on_disconnected);
  return std::unique_ptr<LibcameraSource>(new LibcameraSource(std::move(d)));
}

Status LibcameraSource::start() {
  Impl& d = *impl_;
  if (d.started) return Status::ok();
  lc::ControlList controls(lc::controls::controls);
  const auto frame_us = static_cast<std::int64_t>(1e6 / d.settings.fps);
  const std::int64_t limits[2] = {frame_us, frame_us};
  controls.set(lc::controls::FrameDurationLimits, lc::Span<const std::int64_t, 2>(limits));
  if (d.camera->start(&controls) != 0) {
    return Status::error(StatusCode::kUnavailable, "camera %s would not start",
                         d.camera->id().c_str());
  }
  d.started = true;
  for (auto& request : d.requests)
    STRIDECAM_RETURN_IF_ERROR(d.requeue(request.get()));
  return Status::ok();
}

void LibcameraSource::stop() {
  Impl& d = *impl_;
  if (!d.started) return;
  d.camera->stop();  // completes every queued request as cancelled
  d.started = false;
  std::lock_guard<std::mutex> lock(d.mutex);
  d.completed.clear();
  d.held = nullptr;
}

void LibcameraSource::lock_exposure_and_white_balance() {
  impl_->lock_pending = true;
}

const VideoInfo& LibcameraSource::info() const {
  return impl_->info;
}

std::uint64_t LibcameraSource::dropped_frames() const {
  return impl_->dropped;
}

Status LibcameraSource::next(Frame& frame) {
  Impl& d = *impl_;
  if (!d.started) return Status::error(StatusCode::kFailedPrecondition, "camera not started");
  if (d.held != nullptr) {
    lc::Request* done = d.held;
    d.held = nullptr;
    STRIDECAM_RETURN_IF_ERROR(d.requeue(done));
  }
  for (;;) {
    lc::Request* request = nullptr;
    {
      std::unique_lock<std::mutex> lock(d.mutex);
      const bool woke =
          d.completed_cv.wait_for(lock, std::chrono::milliseconds(d.settings.frame_timeout_ms),
                                  [&] { return !d.completed.empty() || d.disconnected; });
      if (d.disconnected)
        return Status::error(StatusCode::kUnavailable, "the camera was disconnected");
      if (!woke) {
        return Status::error(StatusCode::kUnavailable,
                             "the camera stopped delivering frames (no frame for %d ms)",
                             d.settings.frame_timeout_ms);
      }
      request = d.completed.front();
      d.completed.erase(d.completed.begin());  // a few pointers: no allocation
    }
    if (request->status() != lc::Request::RequestComplete) {
      STRIDECAM_RETURN_IF_ERROR(d.requeue(request));
      continue;
    }
    const lc::FrameBuffer* buffer = request->buffers().begin()->second;
    const unsigned sequence = buffer->metadata().sequence;
    if (d.have_sequence && sequence > d.last_sequence + 1)
      d.dropped += sequence - d.last_sequence - 1;
    d.have_sequence = true;
    d.last_sequence = sequence;
    const lc::ControlList& meta = request->metadata();
    if (const auto e = meta.get(lc::controls::ExposureTime)) d.exposure_us = *e;
    if (const auto g = meta.get(lc::controls::AnalogueGain)) d.gain = *g;
    if (const auto cg = meta.get(lc::controls::ColourGains)) {
      d.colour_gains[0] = (*cg)[0];
      d.colour_gains[1] = (*cg)[1];
    }
    const auto mapped = d.planes_of.find(buffer);
    if (mapped == d.planes_of.end()) {
      STRIDECAM_RETURN_IF_ERROR(d.requeue(request));
      return Status::error(StatusCode::kInternal, "the camera returned a buffer it was not given");
    }
    const Impl::MappedPlanes& planes = mapped->second;
    const lc::StreamConfiguration& cfg = d.config->at(0);
    frame.luma = {planes.y, d.info.width, d.info.height, static_cast<std::ptrdiff_t>(cfg.stride)};
    frame.u = frame.v = {};
    if (planes.u != nullptr && planes.v != nullptr) {
      const int cw = (d.info.width + 1) / 2, ch = (d.info.height + 1) / 2;
      const auto chroma_stride = static_cast<std::ptrdiff_t>(planes.chroma_stride);
      frame.u = {planes.u, cw, ch, chroma_stride};
      frame.v = {planes.v, cw, ch, chroma_stride};
    }
    frame.timestamp_ns = static_cast<std::int64_t>(buffer->metadata().timestamp);
    frame.sequence = sequence;
    d.held = request;
    return Status::ok();
  }
}

}  // namespace stridecam
