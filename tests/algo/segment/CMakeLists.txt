stridecam_add_test(NAME segment_kernels_test SOURCES kernel_twins_test.cpp LIBS stridecam_segment)
stridecam_add_test(NAME segment_parts_test SOURCES background_model_test.cpp mask_parts_test.cpp
                   scene_slope_test.cpp
                   LIBS stridecam_segment)
stridecam_add_test(NAME segment_segmenter_test SOURCES segmenter_test.cpp
                   LIBS stridecam_segment stridecam_allocation_guard)
stridecam_add_test(NAME segment_colour_and_noise_test SOURCES segmenter_colour_test.cpp
                   noise_floor_test.cpp LIBS stridecam_segment)
