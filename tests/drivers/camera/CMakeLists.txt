stridecam_add_test(NAME libcamera_source_test SOURCES libcamera_source_test.cpp LIBS stridecam_camera)
stridecam_add_test(NAME y4m_file_source_test SOURCES y4m_file_source_test.cpp LIBS stridecam_camera)
stridecam_add_test(NAME yuv420_layout_test SOURCES yuv420_layout_test.cpp LIBS stridecam_camera)
stridecam_add_test(NAME opencv_video_source_test SOURCES opencv_video_source_test.cpp
                   LIBS stridecam_camera stridecam::opencv_videoio OFFLINE)
