stridecam_add_test(NAME mismatch_count_test SOURCES mismatch_count_test.cpp bit_mask_test.cpp
                   LIBS stridecam_image)
