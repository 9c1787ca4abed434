# The per-frame tracking shared by `stridecam analyze` and the device: the
# segmenter and the tracker configured one way, model sides made anatomical;
# and the tracked frames carried through the lens model afterwards.
add_library(stridecam_pipeline STATIC
  tracked_undistortion.cpp
  stance_foot_keep_out.cpp
  tracking_stages.cpp
)
target_link_libraries(stridecam_pipeline PUBLIC stridecam_core stridecam_segment stridecam_track
                                                stridecam_body stridecam_gait stridecam_lens)
