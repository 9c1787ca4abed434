# Per-board constants (pin map, UART, sensor mode), the systemd notify
# protocol, and the files installed on the board (config, unit, install.sh).
add_library(stridecam_board STATIC
  board_profile.cpp
  systemd/sd_notifier.cpp
)
target_link_libraries(stridecam_board PUBLIC stridecam_core)
