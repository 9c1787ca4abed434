# libFuzzer targets: clang only, not in the default build. Configured and run
# by tests/fuzz/run_stream_decoder_fuzz.sh (which builds everything with
# -fsanitize=fuzzer-no-link,address,undefined so the fuzzer sees coverage).
option(STRIDECAM_FUZZ "Build libFuzzer targets (needs clang)" OFF)
if(NOT STRIDECAM_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "STRIDECAM_FUZZ needs clang (libFuzzer)")
endif()

add_executable(stream_decoder_fuzz stream_decoder_fuzz.cpp)
target_link_libraries(stream_decoder_fuzz PRIVATE stridecam_protocol)
target_link_options(stream_decoder_fuzz PRIVATE -fsanitize=fuzzer)
