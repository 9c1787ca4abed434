// Raspberry Pi 4 Model B (BCM2711, Cortex-A72): the oldest target.
#pragma once

#include "board/board_profile.hpp"

namespace stridecam::board::rpi4 {

inline constexpr BoardProfile kProfile{
    .name = "rpi4",
    .model_prefix = "Raspberry Pi 4",
    .gpio_chip = "pinctrl-bcm2711",
    .button_line = 17,  // header pin 11, button to ground (pin 9)
    .led_line = 27,     // header pin 13, LED + 330 ohm to ground (pin 14)
    // GPIO 14/15 (pins 8/10); enable_uart=1 in config.txt, and
    // dtoverlay=disable-bt to get the full PL011 instead of the mini UART.
    .uart_device = "/dev/serial0",
    .camera_model = "imx708",  // Camera Module 3
    .sensor_width = 1536,      // 2x2 binned mode, 120 fps
    .sensor_height = 864,
    .output_width = 640,  // what the A72 can segment and track at 120 fps
    .output_height = 360,
    .fps = 120.0,
};

}  // namespace stridecam::board::rpi4
