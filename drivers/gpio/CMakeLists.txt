add_library(stridecam_gpio STATIC gpio_chip_probe.cpp)
target_link_libraries(stridecam_gpio PUBLIC stridecam_core PRIVATE stridecam::gpiod)
