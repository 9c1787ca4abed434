# Serial link to the phone: the SerialPort interface, the termios driver and
# the fake the tests use.
add_library(stridecam_serial STATIC
  termios_serial_port.cpp
  fake_serial_port.cpp
)
target_link_libraries(stridecam_serial PUBLIC stridecam_core)
