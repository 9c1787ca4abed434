# Button and LED: the interfaces, the libgpiod 1.6 drivers, the fakes on a
# virtual clock, the debouncer and the LED pattern player.
add_library(stridecam_gpio STATIC
  gpio_chip_probe.cpp
  button_debouncer.cpp
  fake_button.cpp
  fake_led.cpp
  gpiod_button.cpp
  gpiod_led.cpp
)
target_link_libraries(stridecam_gpio PUBLIC stridecam_core PRIVATE stridecam::gpiod)
