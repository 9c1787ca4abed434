# stridecam-bench analysis (included from tests/bench/CMakeLists.txt).
target_sources(stridecam-bench PRIVATE analysis_bench.cpp analysis_bench_io.cpp
                                       analysis_bench_tracker.cpp analysis_bench_live.cpp)
target_link_libraries(stridecam-bench PRIVATE stridecam_app stridecam_gait_test_data
                                              stridecam_track)
