# The phone viewer (app/viewer) in headless Chromium: host only.
if(CMAKE_CROSSCOMPILING)
  return()
endif()
add_test(NAME viewer_e2e_test
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_viewer_test.sh
                 $<TARGET_FILE:protocol_capture_writer> $<TARGET_FILE:stridecam>
                 ${CMAKE_BINARY_DIR}/test-tmp/viewer)
set_tests_properties(viewer_e2e_test PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 180)
