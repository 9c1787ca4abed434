# Device mode: state machine, controller, pipeline threads, recorder, faults.
add_library(stridecam_device_test_support STATIC clip_camera.cpp foreground_count_processor.cpp
                                                  generated_camera.cpp)
target_link_libraries(stridecam_device_test_support PUBLIC stridecam_device stridecam_serial)

stridecam_add_test(NAME session_state_machine_test SOURCES session_state_machine_test.cpp
                   LIBS stridecam_device)
stridecam_add_test(NAME device_config_test SOURCES device_config_test.cpp LIBS stridecam_device)
target_compile_definitions(device_config_test PRIVATE STRIDECAM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
stridecam_add_test(NAME device_controller_test SOURCES device_controller_test.cpp
                   LIBS stridecam_device)
stridecam_add_test(NAME tracking_processor_test SOURCES tracking_processor_test.cpp
                   LIBS stridecam_device)
stridecam_add_test(NAME session_pipeline_test SOURCES session_pipeline_test.cpp
                   LIBS stridecam_device_test_support stridecam_allocation_guard)
stridecam_add_test(NAME rolled_camera_test SOURCES rolled_camera_test.cpp
                   LIBS stridecam_device_test_support stridecam_gait_test_data)
stridecam_add_test(NAME device_session_test SOURCES device_session_test.cpp
                   LIBS stridecam_device_test_support)
stridecam_add_test(NAME device_tracking_e2e_test SOURCES device_tracking_e2e_test.cpp
                   LIBS stridecam_device_test_support stridecam_allocation_guard stridecam_synth)
stridecam_add_test(NAME device_soak_test SOURCES device_soak_test.cpp
                   LIBS stridecam_device_test_support stridecam_allocation_guard)

add_executable(device_session_child device_session_child.cpp)
target_link_libraries(device_session_child PRIVATE stridecam_device_test_support)
stridecam_add_test(NAME kill_during_session_test SOURCES kill_during_session_test.cpp
                   LIBS stridecam_device)
target_compile_definitions(kill_during_session_test PRIVATE
  STRIDECAM_CHILD_BINARY="$<TARGET_FILE:device_session_child>")
add_dependencies(kill_during_session_test device_session_child)

stridecam_add_test(NAME run_device_command_test SOURCES run_device_command_test.cpp
                   LIBS stridecam_camera)
target_compile_definitions(run_device_command_test PRIVATE
  STRIDECAM_BINARY="$<TARGET_FILE:stridecam>")
add_dependencies(run_device_command_test stridecam)

if(CMAKE_CROSSCOMPILING_EMULATOR)
  list(JOIN CMAKE_CROSSCOMPILING_EMULATOR " " device_emulator)
  target_compile_definitions(kill_during_session_test PRIVATE
    STRIDECAM_TEST_EMULATOR="${device_emulator}")
  target_compile_definitions(device_soak_test PRIVATE STRIDECAM_UNDER_EMULATOR=1)
  target_compile_definitions(device_tracking_e2e_test PRIVATE STRIDECAM_UNDER_EMULATOR=1)
endif()
if(STRIDECAM_SANITIZE)  # paced for a sanitizer build's speed
  target_compile_definitions(device_tracking_e2e_test PRIVATE STRIDECAM_SANITIZER_BUILD=1)
endif()
stridecam_add_test(NAME gait_records_test SOURCES gait_records_test.cpp
                   LIBS stridecam_device stridecam_serial)
stridecam_add_test(NAME link_session_sink_test SOURCES link_session_sink_test.cpp
                   LIBS stridecam_device)
stridecam_add_test(NAME led_pattern_test SOURCES led_pattern_test.cpp LIBS stridecam_device)
