# Pure computation: image views in, numbers out. No I/O, no devices.
add_library(stridecam_core INTERFACE)
target_include_directories(stridecam_core INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(stridecam_core INTERFACE stridecam_build_flags)
if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "aarch64|arm64")
  target_link_libraries(stridecam_core INTERFACE stridecam::simde)
endif()

add_subdirectory(image)
add_subdirectory(segment)
add_subdirectory(body)
add_subdirectory(track)
add_subdirectory(gait)
add_subdirectory(pipeline)
