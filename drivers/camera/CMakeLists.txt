# The .y4m reader alone: no OpenCV, no libcamera, so tools that run under
# valgrind (the callgrind benchmarks) can read clips with it.
add_library(stridecam_y4m STATIC y4m_file_source.cpp)
target_link_libraries(stridecam_y4m PUBLIC stridecam_core)

add_library(stridecam_camera STATIC
  libcamera_device_camera.cpp
  libcamera_probe.cpp
  libcamera_source.cpp
  open_video.cpp
  video_file_device_camera.cpp
  yuv420_layout.cpp
)
target_link_libraries(stridecam_camera PUBLIC stridecam_core stridecam_y4m PRIVATE stridecam::libcamera)
if(STRIDECAM_OFFLINE_TOOLS)
  target_sources(stridecam_camera PRIVATE bgr_chroma.cpp opencv_video_source.cpp)
  target_link_libraries(stridecam_camera PUBLIC stridecam::opencv_videoio stridecam::opencv_imgproc)
endif()
