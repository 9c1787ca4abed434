# Per-board constants (pin map, UART, sensor mode), the composition of a
# board's real drivers, the systemd notify protocol, and the files installed
# on the board (config, unit, install.sh).
add_library(stridecam_board STATIC
  board_profile.cpp
  systemd/sd_notifier.cpp
)
target_link_libraries(stridecam_board PUBLIC stridecam_core)

add_library(stridecam_board_devices STATIC board_devices.cpp)
target_link_libraries(stridecam_board_devices PUBLIC stridecam_board stridecam_camera stridecam_gpio
                                                     stridecam_serial)
