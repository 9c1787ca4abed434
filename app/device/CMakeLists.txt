# Device mode: the session state machine, the pipeline threads and queues, the
# session recorder, the device configuration and `stridecam run`.
add_library(stridecam_device STATIC
  device_command.cpp
  device_config.cpp
  device_controller.cpp
  led_pattern.cpp
  gait_files.cpp
  link_session_sink.cpp
  session_pipeline.cpp
  session_recorder.cpp
  session_sink.cpp
  session_state_machine.cpp
  sink_worker.cpp
  tracking_processor.cpp
)
target_link_libraries(stridecam_device PUBLIC stridecam_core stridecam_app_common stridecam_camera stridecam_gpio
                                              stridecam_storage stridecam_board stridecam_board_devices stridecam_link
                                              stridecam_gait stridecam_pipeline stridecam_contract
                                              stridecam_cli_options Threads::Threads)
