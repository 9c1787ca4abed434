add_library(stridecam_track STATIC
  belt_direction.cpp
  body_pose.cpp
  contract_angles.cpp
  leg_identity.cpp
  leg_labelling.cpp
  polygon_raster.cpp
  fit_quality.cpp
  pose_cost.cpp
  pose_search.cpp
  tracker.cpp
  tracker_acquire.cpp
  tracker_calibrate.cpp
  union_mismatch.cpp
)
target_link_libraries(stridecam_track PUBLIC stridecam_body stridecam_image stridecam_core)
# Bit-identical float results on x86 and arm64: no fused multiply-add
# contraction (GCC contracts by default on arm64; x86-64-v2 has no FMA), so
# every PSO step and rasterised edge rounds the same way on both.
target_compile_options(stridecam_track PRIVATE -ffp-contract=off)
