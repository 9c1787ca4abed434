# Thin: CLI sub-commands, session state machine, protocol.
add_subdirectory(protocol)
add_subdirectory(device)

add_library(stridecam_app STATIC
  analyze/analysis_run.cpp
  analyze/analyze_options.cpp
  analyze/angles_csv.cpp
  cli/analyze_command.cpp
  cli/command_table.cpp
  cli/devices_command.cpp
  cli/option_parser.cpp
  cli/progress_bar.cpp
)
target_link_libraries(stridecam_app PUBLIC stridecam_core stridecam_camera stridecam_gpio stridecam_storage
                                           stridecam_device stridecam_protocol_commands)

add_executable(stridecam main.cpp)
target_link_libraries(stridecam PRIVATE stridecam_app)
