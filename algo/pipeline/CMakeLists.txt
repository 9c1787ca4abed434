# The per-frame tracking shared by `stridecam analyze` and the device: the
# segmenter and the tracker configured one way, model sides made anatomical.
add_library(stridecam_pipeline STATIC tracking_stages.cpp)
target_link_libraries(stridecam_pipeline PUBLIC stridecam_core stridecam_segment stridecam_track
                                                stridecam_body)
