#The lens model : distortion and its inverse, in pixels.Pure computation.
add_library(stridecam_lens STATIC lens_model.cpp)
    target_link_libraries(stridecam_lens PUBLIC stridecam_core)
