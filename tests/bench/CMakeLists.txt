# stridecam-bench: one executable, a sub-command per stage (host only: it
# renders clips with the synthetic generator and reads video with OpenCV).
add_executable(stridecam-bench
  main.cpp
  clip_frames.cpp
  side_by_side.cpp
  segmentation_bench.cpp
  segmentation_report.cpp
  segmentation_scenarios.cpp
  domain_sets.cpp
)
target_link_libraries(stridecam-bench PRIVATE
  stridecam_segment stridecam_synth stridecam_camera stridecam_allocation_guard
  stridecam::opencv_video)
target_compile_definitions(stridecam-bench PRIVATE
  STRIDECAM_SHARED_DIR="${STRIDECAM_SHARED_DIR}"
  STRIDECAM_BENCH_CACHE_DIR="${CMAKE_BINARY_DIR}/bench-clips")

# The segmentation benchmark's callgrind twin: our segmenter and MOG2 on a
# y4m clip, without OpenCV videoio (valgrind 3.19 cannot load its codecs).
add_executable(stridecam-bench-segmentation-cg
  segmentation_callgrind.cpp
  side_by_side.cpp
)
target_link_libraries(stridecam-bench-segmentation-cg PRIVATE
  stridecam_segment stridecam_y4m stridecam_allocation_guard stridecam::opencv_video)

include(analysis_bench.cmake)
include(tracking_bench.cmake)
