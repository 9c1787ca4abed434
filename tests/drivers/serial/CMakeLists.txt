stridecam_add_test(NAME serial_termios_port_test SOURCES termios_serial_port_test.cpp
                   LIBS stridecam_serial util)
stridecam_add_test(NAME serial_fake_port_test SOURCES fake_serial_port_test.cpp
                   LIBS stridecam_serial)
