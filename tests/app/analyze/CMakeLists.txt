add_library(stridecam_mocap_frames STATIC mocap_frames.cpp)
target_link_libraries(stridecam_mocap_frames PUBLIC stridecam_gait_test_data stridecam_app)

stridecam_add_test(NAME gait_outputs_test SOURCES gait_outputs_test.cpp
                   LIBS stridecam_mocap_frames stridecam_app)
stridecam_add_test(NAME report_html_test SOURCES report_html_test.cpp
                   LIBS stridecam_mocap_frames stridecam_app)
stridecam_add_test(NAME calibration_test SOURCES calibration_file_test.cpp
                   LIBS stridecam_app)
if(STRIDECAM_OFFLINE_TOOLS)
  stridecam_add_test(NAME board_calibration_test SOURCES board_calibration_test.cpp
                     LIBS stridecam_app OFFLINE)
  target_compile_definitions(board_calibration_test PRIVATE STRIDECAM_BINARY="$<TARGET_FILE:stridecam>")
  add_dependencies(board_calibration_test stridecam)
  stridecam_add_test(NAME background_image_test SOURCES background_image_test.cpp
                     LIBS stridecam_app OFFLINE)
  stridecam_add_test(NAME overlay_video_test SOURCES overlay_video_test.cpp
                     LIBS stridecam_mocap_frames stridecam_app stridecam::opencv_videoio OFFLINE)
endif()

# report.html in headless Chromium (host only; skipped without chromium). The
# screenshot stays in the build tree: test-tmp/report_screenshot.png.
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME report_screenshot_test
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/report_screenshot_test.sh
                   ${CMAKE_BINARY_DIR}/test-tmp/sample_report.html
                   ${CMAKE_BINARY_DIR}/test-tmp/report_screenshot.png)
  set_tests_properties(report_screenshot_test PROPERTIES SKIP_RETURN_CODE 77
                       FIXTURES_REQUIRED gait_report_sample)
  set_tests_properties(gait_outputs_test PROPERTIES FIXTURES_SETUP gait_report_sample)
endif()
