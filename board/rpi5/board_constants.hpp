// Raspberry Pi 5 (BCM2712 + RP1, Cortex-A76). The header GPIOs sit on the RP1
// chip, whose gpiochip number changed between kernels: it is found by label.
#pragma once

#include "board/board_profile.hpp"

namespace stridecam::board::rpi5 {

inline constexpr BoardProfile kProfile{
    .name = "rpi5",
    .model_prefix = "Raspberry Pi 5",
    .gpio_chip = "pinctrl-rp1",
    .button_line = 17,              // header pin 11, button to ground (pin 9)
    .led_line = 27,                 // header pin 13, LED + 330 ohm to ground (pin 14)
    .uart_device = "/dev/serial0",  // GPIO 14/15 (UART0), enable_uart=1
    .camera_model = "imx708",       // Camera Module 3 on CAM/DISP 0
    .sensor_width = 1536,
    .sensor_height = 864,
    .output_width = 768,
    .output_height = 432,
    .fps = 120.0,
};

}  // namespace stridecam::board::rpi5
