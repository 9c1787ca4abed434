# The link to the phone: the .proto (nanopb-generated structs), COBS + CRC-32
# framing, the stream decoder and the link budget are pure code
# (stridecam_protocol, builds for the board and runs under qemu). The writer
# thread that drains the queues into a SerialPort is stridecam_link.

set(STRIDECAM_LINK_PROTO ${CMAKE_CURRENT_SOURCE_DIR}/stridecam_link.proto)
set(STRIDECAM_LINK_OPTIONS ${CMAKE_CURRENT_SOURCE_DIR}/stridecam_link.options)
set(STRIDECAM_LINK_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated/app/protocol)
set(STRIDECAM_LINK_PB_C ${STRIDECAM_LINK_GENERATED_DIR}/stridecam_link.pb.c)
set(STRIDECAM_LINK_PB_H ${STRIDECAM_LINK_GENERATED_DIR}/stridecam_link.pb.h)

# Shared with the tests (protoc --decode, Python) and the viewer.
set(STRIDECAM_LINK_PROTO ${STRIDECAM_LINK_PROTO} PARENT_SCOPE)

add_custom_command(
  OUTPUT ${STRIDECAM_LINK_PB_C} ${STRIDECAM_LINK_PB_H}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${STRIDECAM_LINK_GENERATED_DIR}
  COMMAND ${STRIDECAM_NANOPB_GENERATOR} --quiet
          -I ${CMAKE_CURRENT_SOURCE_DIR} -D ${STRIDECAM_LINK_GENERATED_DIR}
          -f ${STRIDECAM_LINK_OPTIONS} ${STRIDECAM_LINK_PROTO}
  DEPENDS ${STRIDECAM_LINK_PROTO} ${STRIDECAM_LINK_OPTIONS}
  COMMENT "nanopb: generating stridecam_link.pb.{c,h}"
  VERBATIM)
# Generated code follows nanopb's style, not ours.
set_source_files_properties(${STRIDECAM_LINK_PB_C} PROPERTIES COMPILE_OPTIONS "-w")

add_library(stridecam_protocol STATIC
  ${STRIDECAM_LINK_PB_C}
  crc32.cpp
  cobs.cpp
  link_frame.cpp
  packet_codec.cpp
  stream_decoder.cpp
  link_budget.cpp
  frame_packer.cpp
  link_counters.cpp
  link_streamer.cpp
  packet_text.cpp
)
target_include_directories(stridecam_protocol PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(stridecam_protocol PUBLIC stridecam_core stridecam_body stridecam_app_common
                                                stridecam::nanopb)

add_library(stridecam_link STATIC link_writer.cpp)
target_link_libraries(stridecam_link PUBLIC stridecam_protocol stridecam_serial Threads::Threads)


