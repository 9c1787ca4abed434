stridecam_add_test(NAME mismatch_count_test SOURCES mismatch_count_test.cpp bit_mask_test.cpp
                   LIBS stridecam_image)

add_executable(mismatch_count_bench mismatch_count_bench.cpp)
target_link_libraries(mismatch_count_bench PRIVATE stridecam_image benchmark::benchmark)
