# Gait analysis: smoothing, gait events, stride parameters. Pure computation.
add_library(stridecam_gait STATIC
  banded_solver.cpp
  belt_line.cpp
  belt_slope.cpp
  belt_speed.cpp
  cycle_curves.cpp
  far_leg_pose.cpp
  far_leg_repair.cpp
  fixed_lag_smoother.cpp
  gait_analysis.cpp
  gait_events.cpp
  live_angle_smoother.cpp
  live_far_leg_repair.cpp
  live_gait_detector.cpp
  noise_level.cpp
  series_smoother.cpp
  smoothing_spline.cpp
  stride_parameters.cpp
  stride_totals.cpp
)
target_link_libraries(stridecam_gait PUBLIC stridecam_body stridecam_core Eigen3::Eigen)
