#include "board/board_devices.hpp"

#include "board/board_profile.hpp"
#include "drivers/camera/libcamera_device_camera.hpp"
#include "drivers/gpio/gpiod_led.hpp"
#include "drivers/serial/termios_serial_port.hpp"

namespace stridecam::board {

bool open_board_devices(const BoardDeviceSettings& settings, BoardDevices& devices,
                        void (*report)(std::string_view message)) {
  bool ok = true;
  CameraSettings camera = settings.camera;
  if (const BoardProfile* p = find_board(settings.board)) {
    camera.sensor_width = p->sensor_width;
    camera.sensor_height = p->sensor_height;
  }
  if (auto opened = LibcameraDeviceCamera::open(camera)) {
    devices.camera = std::move(opened.value());
  } else {
    report(opened.status().message());
    ok = false;
  }
  if (auto opened = GpiodButton::open(settings.button)) {
    devices.button = std::move(opened.value());
  } else {
    report(opened.status().message());
    ok = false;
  }
  if (devices.button) {
    if (auto opened = GpiodLed::open(settings.led)) {
      devices.led = std::move(opened.value());
    } else {
      report(opened.status().message());
      ok = false;
    }
  }
  devices.serial = std::make_unique<drivers::TermiosSerialPort>(settings.serial_device.c_str(),
                                                                settings.serial_baud);
  return ok;
}

}  // namespace stridecam::board
