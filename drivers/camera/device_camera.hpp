// The camera as a device session uses it: started when the runner presses the button,
// stopped at the end of the session, restartable after it was lost. The live
// implementation wraps LibcameraSource; tests use a generated-frame fake.
#pragma once

#include <cstdint>

#include "algo/core/status.hpp"
#include "drivers/camera/frame_source.hpp"

namespace stridecam {

class DeviceCamera {
 public:
  virtual ~DeviceCamera() = default;
  // Opens the camera if needed and starts streaming. kNotFound when there is
  // no camera ("no camera found").
  virtual Status start() = 0;
  // Stops streaming. Called from another thread than frames().next(), but
  // only once that thread has left next(): next() must therefore return
  // within a bounded time (a frame, or the driver's frame timeout when the
  // camera went silent).
  virtual void stop() = 0;
  // Valid between start() and stop().
  virtual FrameSource& frames() = 0;
  // Called once exposure has settled, before the background is learned, so
  // background and runner are seen with the same exposure and colour gains.
  virtual Status lock_exposure() = 0;
  // Frames the driver lost (its buffers were all in use).
  virtual std::uint64_t dropped_frames() const = 0;
};

}  // namespace stridecam
