# Header-only building blocks that app/device and app/protocol share without
# depending on each other: the lock-free SPSC ring.
add_library(stridecam_app_common INTERFACE)
target_link_libraries(stridecam_app_common INTERFACE stridecam_core)
