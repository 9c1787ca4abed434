add_library(stridecam_image STATIC
  bit_mask.cpp
  mismatch_count.cpp
)
target_link_libraries(stridecam_image PUBLIC stridecam_core)
