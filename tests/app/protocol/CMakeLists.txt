# Protocol tests. Pure ones run on every build (the aarch64 one under qemu);
# those needing protoc, Python's protobuf or Chromium are host-only.
add_library(stridecam_protocol_test_support STATIC
  protocol_fixture.cpp
  gait_session.cpp
)
target_link_libraries(stridecam_protocol_test_support PUBLIC stridecam_protocol)

stridecam_add_test(NAME protocol_cobs_crc_test SOURCES cobs_crc_test.cpp LIBS stridecam_protocol)
stridecam_add_test(NAME protocol_stream_decoder_test SOURCES stream_decoder_test.cpp
                   LIBS stridecam_protocol_test_support)
stridecam_add_test(NAME protocol_link_budget_test SOURCES link_budget_test.cpp
                   LIBS stridecam_protocol_test_support)
stridecam_add_test(NAME protocol_frame_packer_test SOURCES frame_packer_test.cpp
                   LIBS stridecam_protocol)
stridecam_add_test(NAME protocol_fit_percent_test SOURCES fit_percent_test.cpp
                   LIBS stridecam_protocol)
stridecam_add_test(NAME protocol_wire_segment_order_test SOURCES wire_segment_order_test.cpp
                   LIBS stridecam_protocol stridecam_body)
target_compile_definitions(protocol_wire_segment_order_test PRIVATE
  STRIDECAM_LINK_PROTO="${PROJECT_SOURCE_DIR}/app/protocol/stridecam_link.proto")
stridecam_add_test(NAME protocol_link_streamer_test SOURCES link_streamer_test.cpp
                   LIBS stridecam_link stridecam_allocation_guard)
stridecam_add_test(NAME protocol_packet_text_test SOURCES packet_text_test.cpp
                   LIBS stridecam_protocol_test_support)
# Real pty pairs at 115200 and 9600 baud, 10 s of 120 fps session each.
stridecam_add_test(NAME protocol_link_pty_test SOURCES link_pty_test.cpp
                   LIBS stridecam_link stridecam_protocol_test_support util)
# Real-time through a pty pair: alone, so other tests' load cannot starve it.
set_tests_properties(protocol_link_pty_test PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)

# Writes capture files (every message type; a realistic session) for the
# interoperability, viewer and fuzz-seed steps.
add_executable(protocol_capture_writer capture_writer.cpp)
target_link_libraries(protocol_capture_writer PRIVATE stridecam_protocol_test_support)
target_compile_definitions(protocol_capture_writer PRIVATE
  STRIDECAM_SHARED_DIR="${STRIDECAM_SHARED_DIR}")

if(NOT CMAKE_CROSSCOMPILING)
  find_program(STRIDECAM_PROTOC protoc)
  # Debian's interpreter: its python3-protobuf is the client under test.
  find_program(STRIDECAM_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(STRIDECAM_PROTOC AND STRIDECAM_DEBIAN_PYTHON)
    add_test(NAME protocol_interop_test
             COMMAND ${STRIDECAM_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/interop_test.py
                     --capture-writer $<TARGET_FILE:protocol_capture_writer>
                     --decoder $<TARGET_FILE:stridecam>
                     --proto ${PROJECT_SOURCE_DIR}/app/protocol/stridecam_link.proto
                     --protoc ${STRIDECAM_PROTOC}
                     --work-dir ${CMAKE_BINARY_DIR}/test-tmp/protocol_interop)
    set_tests_properties(protocol_interop_test PROPERTIES SKIP_RETURN_CODE 77)
  endif()
endif()

stridecam_add_test(NAME protocol_commands_test SOURCES protocol_commands_test.cpp
                   LIBS stridecam_protocol_test_support util OFFLINE)
if(TARGET protocol_commands_test)
  target_compile_definitions(protocol_commands_test PRIVATE
    PROTOCOL_COMMANDS_TOOL="$<TARGET_FILE:stridecam>")
  add_dependencies(protocol_commands_test stridecam)
endif()

