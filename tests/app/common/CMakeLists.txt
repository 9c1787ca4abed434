# The building blocks app/device and app/protocol share.
stridecam_add_test(NAME spsc_queue_test SOURCES spsc_queue_test.cpp
                   LIBS stridecam_app_common Threads::Threads)
