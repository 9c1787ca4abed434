# Fuzz targets for every parser of outside input, each a LLVMFuzzerTestOneInput:
#   stream_decoder     link bytes (`decode`, the phone side)
#   y4m_reader         .y4m videos (drivers/camera/y4m_file_source)
#   calibration_file   camera calibration files (app/calibrate)
#   body_model_text    body-model files and PGM label images (algo/body)
#   device_config      /etc/stridecam.conf (app/device)
#   option_parser      sub-command arguments (app/cli)
# Every build links them with fuzz_replay_main.cpp and ctest replays the
# committed corpus tests/fuzz/corpus/<target>/ (seeds and every crash ever
# found) through each, in every preset (host, host-asan, aarch64 under qemu).
# With STRIDECAM_FUZZ (clang; tests/fuzz/run_fuzzers.sh) they link libFuzzer
# instead and the fuzzer runs them.
option(STRIDECAM_FUZZ "Link the fuzz targets with libFuzzer (needs clang)" OFF)
if(STRIDECAM_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "STRIDECAM_FUZZ needs clang (libFuzzer)")
endif()

function(stridecam_add_fuzz_target name)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${ARGN})
  if(STRIDECAM_FUZZ)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${name}_fuzz PRIVATE fuzz_replay_main.cpp)
    add_test(NAME fuzz_${name}_corpus
             COMMAND ${name}_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  endif()
endfunction()

stridecam_add_fuzz_target(stream_decoder stridecam_protocol)
stridecam_add_fuzz_target(y4m_reader stridecam_camera)
stridecam_add_fuzz_target(calibration_file stridecam_app)
stridecam_add_fuzz_target(body_model_text stridecam_body)
stridecam_add_fuzz_target(device_config stridecam_device)
stridecam_add_fuzz_target(option_parser stridecam_app)
