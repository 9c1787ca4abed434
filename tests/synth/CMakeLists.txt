# Synthetic side-view treadmill videos with exact truth (issue 3). The library
# builds everywhere (y4m output needs only OpenCV core/imgproc, so the device
# tests render their clips under qemu too); mp4 output, contact sheets, the
# tool and its tests need the host-only OpenCV videoio/imgcodecs.
add_library(stridecam_synth STATIC
  angles.cpp body.cpp bvh.cpp clip_renderer.cpp domain.cpp fukuchi.cpp generator.cpp
  loop.cpp motion.cpp motion_csv.cpp scenarios.cpp scene.cpp scene_domain.cpp truth_files.cpp upper_body.cpp
  validate.cpp y4m_writer.cpp)
target_link_libraries(stridecam_synth PUBLIC stridecam_core stridecam_body stridecam_contract Eigen3::Eigen stridecam::opencv_core
  stridecam::opencv_imgproc)
target_compile_definitions(stridecam_synth PRIVATE STRIDECAM_SHARED_DIR="${STRIDECAM_SHARED_DIR}")
if(NOT STRIDECAM_OFFLINE_TOOLS)
  return()
endif()
target_sources(stridecam_synth PRIVATE contact_sheet.cpp domain_clips.cpp)
target_link_libraries(stridecam_synth PUBLIC stridecam::opencv_videoio stridecam::opencv_imgcodecs)

add_executable(stridecam-synth main.cpp)
target_link_libraries(stridecam-synth PRIVATE stridecam_synth)

stridecam_add_test(NAME synth_validation_test SOURCES synth_validation_test.cpp
                   LIBS stridecam_synth OFFLINE)
stridecam_add_test(NAME synth_clip_test SOURCES synth_clip_test.cpp
                   LIBS stridecam_synth OFFLINE)
stridecam_add_test(NAME synth_motion_test SOURCES synth_motion_test.cpp
                   LIBS stridecam_synth OFFLINE)
stridecam_add_test(NAME synth_domain_test SOURCES synth_domain_test.cpp
                   LIBS stridecam_synth OFFLINE)
