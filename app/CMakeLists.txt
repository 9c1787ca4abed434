# Thin: CLI sub-commands, the offline analysis, the session state machine
# (device/), the protocol (protocol/), the contract's files (contract/), what
# several of them share (common/) and the phone viewer (viewer/).
add_subdirectory(common)
add_subdirectory(contract)
add_subdirectory(protocol)
add_subdirectory(device)

# The sub-commands' option parser, shared with `stridecam run` (device/).
add_library(stridecam_cli_options STATIC cli/option_parser.cpp)
target_link_libraries(stridecam_cli_options PUBLIC stridecam_core)

add_library(stridecam_app STATIC
  analyze/analysis_run.cpp
  analyze/analyze_options.cpp
  analyze/frame_tracking.cpp
  analyze/gait_outputs.cpp
  analyze/overlay_video.cpp
  analyze/report_html.cpp
  analyze/svg_plot.cpp
  analyze/timeline_plot.cpp
  calibrate/camera_calibration.cpp
  cli/analyze_command.cpp
  cli/calibrate_command.cpp
  cli/command_table.cpp
  cli/decode_command.cpp
  cli/devices_command.cpp
  cli/progress_bar.cpp
  cli/replay_command.cpp
)
target_link_libraries(stridecam_app PUBLIC stridecam_core stridecam_camera stridecam_gpio stridecam_storage
                                           stridecam_gait stridecam_segment stridecam_track stridecam_body
                                           stridecam_device stridecam_link stridecam_pipeline
                                           stridecam_contract stridecam_cli_options
                                           stridecam::opencv_imgproc)
# Finding checkerboards and Zhang's calibration need OpenCV calib3d/imgcodecs,
# which only the host (offline) build has; reading a calibration file and
# undistorting frames work everywhere.
if(STRIDECAM_OFFLINE_TOOLS)
  # libpng directly for PNG photos: its simplified API reports a damaged file
  # as a value, where OpenCV's decoder lets libpng print to stderr.
  find_package(PNG REQUIRED)
  target_sources(stridecam_app PRIVATE analyze/background_image.cpp calibrate/board_calibration.cpp)
  target_link_libraries(stridecam_app PUBLIC stridecam::opencv_calib3d stridecam::opencv_imgcodecs
                                             PNG::PNG)
endif()

add_executable(stridecam main.cpp)
target_link_libraries(stridecam PRIVATE stridecam_app)
