// The one place where a board's real drivers are put together (PX4's boards/
// habit): the camera through libcamera, the button and LED through libgpiod,
// the phone link's UART through termios. app/ gets them as interfaces and
// never names a driver; tests hand it fakes instead.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "drivers/camera/device_camera.hpp"
#include "drivers/camera/libcamera_source.hpp"
#include "drivers/gpio/button_input.hpp"
#include "drivers/gpio/gpiod_button.hpp"
#include "drivers/gpio/led_output.hpp"
#include "drivers/serial/serial_port.hpp"

namespace stridecam::board {

struct BoardDeviceSettings {
  std::string board;      // a BoardProfile name; its sensor mode is selected when known
  CameraSettings camera;  // the processing stream (sensor mode filled in from the board)
  GpioLineSettings button, led;
  std::string serial_device;
  std::uint32_t serial_baud = 115200;
};

struct BoardDevices {
  std::unique_ptr<DeviceCamera> camera;
  std::unique_ptr<ButtonInput> button;
  std::unique_ptr<LedOutput> led;
  std::unique_ptr<drivers::SerialPort> serial;  // opened later, by the link's writer
};

// Opens every device; each missing one is reported through `report` in one
// sentence. False when any is missing (the LED is not tried without the
// button's chip: no second message about the same chip).
bool open_board_devices(const BoardDeviceSettings& settings, BoardDevices& devices,
                        void (*report)(std::string_view message));

}  // namespace stridecam::board
