# The tracking benchmark (issue 5): a sub-command of stridecam-bench, and its
# callgrind twin without OpenCV (see callgrind_tracking.sh).
set(STRIDECAM_TRACKING_BENCH_SOURCES tracking_bench.cpp tracking_bench_bounds.cpp tracking_bench_io.cpp
                                     tracking_bench_score.cpp rank_correlation.cpp)
target_sources(stridecam-bench PRIVATE ${STRIDECAM_TRACKING_BENCH_SOURCES})
target_link_libraries(stridecam-bench PRIVATE stridecam_track stridecam_pipeline stridecam_gait
                                              stridecam_y4m)
add_executable(stridecam-bench-tracking-cg tracking_callgrind_main.cpp
                                           ${STRIDECAM_TRACKING_BENCH_SOURCES})
target_link_libraries(stridecam-bench-tracking-cg PRIVATE stridecam_track stridecam_segment
                                                          stridecam_pipeline stridecam_gait
                                                          stridecam_y4m)
target_compile_definitions(stridecam-bench-tracking-cg PRIVATE STRIDECAM_TRACKING_BENCH_NO_SYNTH=1
  STRIDECAM_BENCH_CACHE_DIR="${CMAKE_BINARY_DIR}/bench-clips")
